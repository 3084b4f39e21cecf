#include "hydroleg/io/external_tool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace hydroleg {

std::optional<std::string> findExecutable(const std::string& name) {
    if (name.find('/') != std::string::npos)
        return access(name.c_str(), X_OK) == 0 ? std::optional<std::string>(name) : std::nullopt;
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty()) dir = ".";
        const std::string candidate = (std::filesystem::path(dir) / name).string();
        if (access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate))
            return candidate;
    }
    return std::nullopt;
}

ToolResult runTool(const std::vector<std::string>& argv) {
    ToolResult result;
    if (argv.empty()) return result;
    const auto exe = findExecutable(argv[0]);
    if (!exe) {
        result.output = argv[0] + ": not found on PATH";
        return result;
    }
    // Collect stdout and stderr in a temporary file: simple, and no pipe can fill up.
    char log_name[] = "/tmp/hydroleg_tool_XXXXXX";
    const int log_fd = mkstemp(log_name);
    if (log_fd < 0) {
        result.output = "cannot create a temporary file for " + argv[0] + "'s output";
        return result;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe->c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc == 0) {
        int status = 0;
        if (waitpid(pid, &status, 0) == pid && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    } else {
        result.output = "cannot start " + *exe + "\n";
    }
    lseek(log_fd, 0, SEEK_SET);
    char buf[4096];
    ssize_t n;
    while ((n = read(log_fd, buf, sizeof buf)) > 0) result.output.append(buf, static_cast<size_t>(n));
    close(log_fd);
    unlink(log_name);
    return result;
}

std::string assembleVideo(const std::string& out_dir, double fps) {
    if (!findExecutable("ffmpeg"))
        throw std::runtime_error(
            "--video needs ffmpeg, which is not on PATH: install it with `sudo apt-get install "
            "ffmpeg` (the frames are in " + out_dir + ")");
    const std::string mp4 = (std::filesystem::path(out_dir) / "run.mp4").string();
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", fps);
    const ToolResult r = runTool({"ffmpeg", "-y", "-loglevel", "error", "-framerate", rate, "-i",
                                  (std::filesystem::path(out_dir) / "frame_%05d.png").string(),
                                  "-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
                                  "pad=ceil(iw/2)*2:ceil(ih/2)*2", mp4});
    if (r.exit_code != 0) throw std::runtime_error("ffmpeg failed making " + mp4 + ":\n" + r.output);
    return mp4;
}

}  // namespace hydroleg
