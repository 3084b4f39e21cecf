// One run per output folder: an exclusive advisory lock (flock) on DIR/.hydroleg.lock, held for
// the life of the object, with the holder's pid written in the file. A second run into the same
// folder is refused with an InputError naming the process that holds it; a crashed holder's lock
// is released by the kernel, so a stale file never blocks.
#pragma once

#include <string>

namespace hydroleg {

class OutputLock {
public:
    /// Throws InputError when another process holds DIR's lock or the file cannot be made.
    explicit OutputLock(const std::string& dir);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

private:
    int fd_ = -1;
};

}  // namespace hydroleg
