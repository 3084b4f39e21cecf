# The expected outcome of every input the fuzzers saved (fuzz/regressions/<input>/FILE), asserted
# by tests/test_fuzz_regressions.cpp: `runs` (accepted; a scenario also reaches its first ticks)
# or `refused` with the text its InputError must hold (the file and key that are wrong). A new
# finding is fixed, saved beside these, and given its line here.
scenario/long-model-path-filesystem-error.yaml: {outcome: refused, names: "input.yaml:19:1: name: duplicate key 'name' (first at line 2)"}
# the same input's first document alone (since duplicate keys are refused, the whole one no longer reaches the model path)
scenario/long-model-path-once.yaml: {outcome: refused, names: "input.yaml:3:8: model: model file not found"}
urdf/joint-loop-urdfdom-leak.urdf: {outcome: refused, names: "input.urdf: URDF has no joint 'r_knee_pitch'"}
