// Bundles the page (src/main.js, three.js, uPlot and the CSS) into OUT/replay.js and
// OUT/replay.css, which `hydroleg view` inlines into each replay.html. No network: the packages
// come from node_modules (npm ci, from package-lock.json).
import * as esbuild from 'esbuild';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const here = path.dirname(fileURLToPath(import.meta.url));
const out = path.resolve(process.argv[2] || path.join(here, '..', 'build', 'web'));
await esbuild.build({
  entryPoints: [path.join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['chrome100', 'firefox100', 'safari15'],
  outfile: path.join(out, 'replay.js'),
  legalComments: 'eof',
  logLevel: 'warning',
});
console.log(`  bundled ${path.join(out, 'replay.js')} and replay.css`);
