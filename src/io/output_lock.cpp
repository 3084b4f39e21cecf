#include "hydroleg/io/output_lock.h"

#include "hydroleg/io/yaml_check.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace hydroleg {

OutputLock::OutputLock(const std::string& dir) {
    const std::string path = dir + "/.hydroleg.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(path, std::string("cannot create the output folder's lock (") + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        char buf[32] = {0};
        const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
        ::close(fd_);
        fd_ = -1;
        const std::string holder = n > 0 ? std::string(buf, buf + n) : std::string("another process");
        throw InputError(dir, "another hydroleg run is writing into this folder (process " +
                         holder.substr(0, holder.find('\n')) + "); wait for it or choose another --out");
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // the lock holds without the pid; the message of a refused run then says less
    }
}

OutputLock::~OutputLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace hydroleg
