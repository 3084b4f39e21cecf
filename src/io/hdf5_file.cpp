#include "hydroleg/io/hdf5_file.h"

#include "hydroleg/io/file_write.h"
#include "hydroleg/io/yaml_check.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace hydroleg {

namespace {

// libhdf5 is opened on first use (dlopen), as the renderer opens OSMesa: linked, it and the
// libraries it needs (curl, OpenSSL, LDAP, Kerberos: 32 more) cost every hydroleg process 10 ms
// of start-up, 3-6 % of a trial, whether or not it writes HDF5. Its header gives the types and
// constants; its functions and the globals behind its macros come through lib().
#define HYDROLEG_HDF5_FUNCTIONS(X) \
    X(H5Aclose) X(H5Acreate2) X(H5Adelete) X(H5Aexists) \
    X(H5Aget_space) X(H5Aopen) X(H5Aread) X(H5Awrite) \
    X(H5Dclose) X(H5Dcreate2) X(H5Dget_space) X(H5Dopen2) \
    X(H5Dread) X(H5Dset_extent) X(H5Dwrite_chunk) X(H5Eclear2) \
    X(H5Eset_auto2) X(H5Ewalk2) X(H5Fclose) X(H5Fcreate) \
    X(H5Fflush) X(H5Fget_vfd_handle) X(H5Fopen) X(H5Fstart_swmr_write) \
    X(H5Gclose) X(H5Gcreate2) X(H5Gopen2) X(H5Lexists) \
    X(H5Pclose) X(H5Pcreate) X(H5Pset_chunk) X(H5Pset_deflate) \
    X(H5Pset_fill_time) X(H5Pset_libver_bounds) X(H5Pset_link_creation_order) X(H5Pset_metadata_read_attempts) \
    X(H5Pset_shuffle) \
    X(H5Sclose) X(H5Screate) X(H5Screate_simple) X(H5Sget_simple_extent_dims) \
    X(H5Tclose) X(H5Tcopy) X(H5Tset_cset) X(H5Tset_size) \
    X(H5dont_atexit) X(H5free_memory) X(H5open)

// the access flags without the macros' H5check()/H5open() calls (H5Fpublic.h's values)
constexpr unsigned kAccReadOnly = 0x0000u, kAccReadWrite = 0x0001u, kAccTruncate = 0x0002u, kAccSwmrRead = 0x0040u;

struct Library {
#define X(name) decltype(&::name) name = nullptr;
    HYDROLEG_HDF5_FUNCTIONS(X)
#undef X
    hid_t T_C_S1 = -1, T_IEEE_F64LE = -1, T_NATIVE_DOUBLE = -1;
    hid_t P_FILE_ACCESS = -1, P_GROUP_CREATE = -1, P_DATASET_CREATE = -1;
    std::string error;  ///< why it could not be loaded; "" when it was
};

Library loadLibrary() {
    Library l;
    void* so = ::dlopen(HYDROLEG_HDF5_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!so) {
        const char* e = ::dlerror();
        l.error = std::string("cannot load HDF5 (") + (e ? e : HYDROLEG_HDF5_LIBRARY) + "; apt-get install libhdf5-103-1)";
        return l;
    }
    bool ok = true;
#define X(name) ok = ok && (l.name = reinterpret_cast<decltype(&::name)>(::dlsym(so, #name))) != nullptr;
    HYDROLEG_HDF5_FUNCTIONS(X)
#undef X
    const auto global = [&](const char* name) {
        const void* p = ::dlsym(so, name);
        ok = ok && p;
        return p ? *static_cast<const hid_t*>(p) : hid_t(-1);
    };
    if (ok) l.H5dont_atexit();  // before the library starts: see quietErrors()
    if (ok && l.H5open() < 0) ok = false;  // the globals below are set by it
    l.T_C_S1 = global("H5T_C_S1_g");
    l.T_IEEE_F64LE = global("H5T_IEEE_F64LE_g");
    l.T_NATIVE_DOUBLE = global("H5T_NATIVE_DOUBLE_g");
    l.P_FILE_ACCESS = global("H5P_CLS_FILE_ACCESS_ID_g");
    l.P_GROUP_CREATE = global("H5P_CLS_GROUP_CREATE_ID_g");
    l.P_DATASET_CREATE = global("H5P_CLS_DATASET_CREATE_ID_g");
    if (!ok) l.error = std::string(HYDROLEG_HDF5_LIBRARY) + " lacks the HDF5 1.10 functions hydroleg uses";
    return l;
}

/// The library, loaded once; std::runtime_error if it cannot be.
const Library& lib() {
    static const Library l = loadLibrary();
    if (!l.error.empty()) throw std::runtime_error(l.error);
    return l;
}

// Shuffle (bytes of equal significance together) then deflate, HDF5's own filters, applied here
// (Chunk below) and the chunks written as they are: the filters' pipeline would set up zlib and
// its buffers afresh for every chunk, which cost a side-to-side run 0.5 s of page faults.
// Level 1: docs/performance.md's sizes and times.
constexpr int kDeflateLevel = 1;

/// One column's chunk through HDF5's shuffle and deflate filters, with zlib's state and the
/// buffers kept from chunk to chunk.
class ChunkEncoder {
public:
    ChunkEncoder() {
        stream_.zalloc = Z_NULL, stream_.zfree = Z_NULL, stream_.opaque = Z_NULL;
        ok_ = deflateInit(&stream_, kDeflateLevel) == Z_OK;
    }
    ~ChunkEncoder() {
        if (ok_) deflateEnd(&stream_);
    }
    ChunkEncoder(const ChunkEncoder&) = delete;
    ChunkEncoder& operator=(const ChunkEncoder&) = delete;

    /// `n` doubles shuffled (byte b of element i to b·n + i, as H5Z_FILTER_SHUFFLE with an
    /// 8-byte element), then deflated in zlib's format (as H5Z_FILTER_DEFLATE) into `out`, cut
    /// to its length; false if zlib fails.
    bool encode(const double* values, std::size_t n, std::vector<unsigned char>& out) {
        if (!ok_) return false;
        const std::size_t bytes = n * sizeof(double);
        shuffled_.resize(bytes);
        const auto* in = reinterpret_cast<const unsigned char*>(values);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t b = 0; b < sizeof(double); ++b) shuffled_[b * n + i] = in[i * sizeof(double) + b];
        out.resize(deflateBound(&stream_, static_cast<uLong>(bytes)));
        if (deflateReset(&stream_) != Z_OK) return false;
        stream_.next_in = shuffled_.data();
        stream_.avail_in = static_cast<uInt>(bytes);
        stream_.next_out = out.data();
        stream_.avail_out = static_cast<uInt>(out.size());
        if (deflate(&stream_, Z_FINISH) != Z_STREAM_END) return false;
        out.resize(out.size() - stream_.avail_out);
        return true;
    }

private:
    z_stream stream_{};
    bool ok_ = false;
    std::vector<unsigned char> shuffled_;
};

/// One lock for every call here: the file's state (Shared) and HDF5's, whose own thread-safe
/// build serialises calls anyway.
std::recursive_mutex& hdf5Lock() {
    static std::recursive_mutex m;
    return m;
}

/// HDF5's own report stays off stderr: its reason reaches the caller in the WriteError. (Debian's
/// libhdf5 is built thread-safe, so the setting is each thread's own.) The library was told, as
/// it was loaded, not to close files at the process's exit: a file whose writes failed cannot
/// close (below), and HDF5's own exit handler crashes closing it again.
void quietErrors() {
    thread_local bool quiet = false;
    if (!quiet) lib().H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), quiet = true;
}

/// The reason of the last failure on this thread's HDF5 error stack: the OS's, where the file
/// driver recorded one ("errno = 28, error message = 'No space left on device'"), else the
/// innermost description.
std::string failureReason() {
    struct Walk {
        std::string os, innermost;
    } w;
    lib().H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
            auto* w = static_cast<Walk*>(data);
            const std::string desc = e->desc ? e->desc : "";
            if (n == 0) w->innermost = desc;
            const std::string tag = "error message = '";
            const auto at = desc.find(tag);
            if (w->os.empty() && at != std::string::npos) {
                const auto end = desc.find('\'', at + tag.size());
                w->os = desc.substr(at + tag.size(), end == std::string::npos ? std::string::npos : end - at - tag.size());
            }
            return 0;
        },
        &w);
    lib().H5Eclear2(H5E_DEFAULT);
    if (!w.os.empty()) return w.os;
    if (!w.innermost.empty()) return "HDF5: " + w.innermost;
    return errno ? std::strerror(errno) : "HDF5 error";
}

/// An HDF5 id closed by its own close function when it goes.
class Id {
public:
    Id() = default;
    Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    ~Id() { reset(); }
    Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
    Id& operator=(Id&& o) noexcept {
        if (this != &o) reset(), id_ = o.id_, close_ = o.close_, o.id_ = H5I_INVALID_HID;
        return *this;
    }
    operator hid_t() const { return id_; }
    bool ok() const { return id_ >= 0; }
    herr_t reset() {
        herr_t rc = 0;
        if (id_ >= 0 && close_) rc = close_(id_);
        id_ = H5I_INVALID_HID;
        return rc;
    }

private:
    hid_t id_ = H5I_INVALID_HID;
    herr_t (*close_)(hid_t) = nullptr;
};

Id stringType() {
    Id t(lib().H5Tcopy(lib().T_C_S1), lib().H5Tclose);
    lib().H5Tset_size(t, H5T_VARIABLE);
    lib().H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
}

/// A scalar string attribute `name` = `text` on `object`; false on failure.
bool putText(hid_t object, const std::string& name, const std::string& text) {
    const Id type = stringType();
    const Id space(lib().H5Screate(H5S_SCALAR), lib().H5Sclose);
    if (lib().H5Aexists(object, name.c_str()) > 0 && lib().H5Adelete(object, name.c_str()) < 0) return false;
    const Id attr(lib().H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), lib().H5Aclose);
    if (!attr.ok()) return false;
    const char* p = text.c_str();
    return lib().H5Awrite(attr, type, &p) >= 0;
}

/// A string attribute (scalar) of `object`, or nullopt.
std::optional<std::string> getText(hid_t object, const std::string& name) {
    if (lib().H5Aexists(object, name.c_str()) <= 0) return std::nullopt;
    const Id attr(lib().H5Aopen(object, name.c_str(), H5P_DEFAULT), lib().H5Aclose);
    if (!attr.ok()) return std::nullopt;
    const Id type = stringType();
    char* p = nullptr;
    if (lib().H5Aread(attr, type, &p) < 0 || !p) return std::nullopt;
    std::string s(p);
    lib().H5free_memory(p);
    return s;
}

}  // namespace

struct Hdf5File::Shared {
    std::string path;
    Id file;
    bool appending = false;  ///< SWMR writing started: no new objects
    std::string error;       ///< the first failure, repeated by every later call
    [[noreturn]] void fail(const std::string& why) {
        if (error.empty()) error = why, seal();
        throw WriteError(path, error);
    }
    /// After a failed write the file takes no more bytes: HDF5's file descriptor is swapped for
    /// a read-only one on the same file, so that closing cannot write a superblock that names
    /// space the failed writes never filled. What is on disk stays the file as of its last
    /// flush, which opens and reads whole (SWMR).
    void seal() {
        void* handle = nullptr;
        if (!file.ok() || lib().H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) < 0 || !handle) return;
        const int fd = *static_cast<int*>(handle);
        const int ro = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (ro < 0) return;
        ::dup2(ro, fd);
        ::close(ro);
    }
    void check() const {
        if (!error.empty()) throw WriteError(path, error);
    }
    /// SWMR from the first row on: every object is made by then.
    void startAppending() {
        if (appending) return;
        if (lib().H5Fstart_swmr_write(file) < 0) fail(failureReason());
        appending = true;
    }
};

namespace {

class Hdf5Table final : public RowSink {
public:
    Hdf5Table(std::shared_ptr<Hdf5File::Shared> file, const std::string& group, const std::vector<ColumnInfo>& columns,
              std::size_t chunk_rows)
        : file_(std::move(file)), chunk_(std::max<std::size_t>(1, chunk_rows)), columns_(columns.size()) {
        path_ = file_->path;
        name_ = group;
        Id gcpl(lib().H5Pcreate(lib().P_GROUP_CREATE), lib().H5Pclose);
        lib().H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
        group_ = Id(lib().H5Gcreate2(file_->file, group.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), lib().H5Gclose);
        if (!group_.ok()) file_->fail(failureReason());
        Id dcpl(lib().H5Pcreate(lib().P_DATASET_CREATE), lib().H5Pclose);
        const hsize_t chunk = chunk_;
        lib().H5Pset_chunk(dcpl, 1, &chunk);
        lib().H5Pset_shuffle(dcpl);
        lib().H5Pset_deflate(dcpl, kDeflateLevel);
        lib().H5Pset_fill_time(dcpl, H5D_FILL_TIME_NEVER);  // every element is written
        const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
        const Id space(lib().H5Screate_simple(1, &zero, &unlimited), lib().H5Sclose);
        for (const ColumnInfo& c : columns) {
            Id ds(lib().H5Dcreate2(group_, c.name.c_str(), lib().T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), lib().H5Dclose);
            if (!ds.ok() || !putText(ds, "unit", c.unit) || !putText(ds, "meaning", c.meaning))
                file_->fail(failureReason() + ", column " + c.name);
            datasets_.push_back(std::move(ds));
        }
        // the columns' order, as an array of strings
        std::vector<const char*> names;
        for (const ColumnInfo& c : columns) names.push_back(c.name.c_str());
        const hsize_t n = names.size();
        const Id type = stringType();
        const Id aspace(lib().H5Screate_simple(1, &n, nullptr), lib().H5Sclose);
        const Id attr(lib().H5Acreate2(group_, "columns", type, aspace, H5P_DEFAULT, H5P_DEFAULT), lib().H5Aclose);
        if (!attr.ok() || lib().H5Awrite(attr, type, names.data()) < 0) file_->fail(failureReason());
        buffer_.assign(columns_ * chunk_, 0.0);
        encoded_.resize(columns_);
    }

    ~Hdf5Table() override {
        try {
            close();
        } catch (const std::exception&) {
        }
    }

    void writeRow(const std::vector<double>& row) override {
        file_->check();
        if (row.size() != columns_)
            throw std::invalid_argument(path_ + ": " + name_ + " row has " + std::to_string(row.size()) +
                                        " values, the table has " + std::to_string(columns_) + " columns");
        for (std::size_t c = 0; c < columns_; ++c) buffer_[c * chunk_ + pending_] = row[c];
        if (++pending_ == chunk_) writePending();
    }

    void flush() override {
        file_->check();
        if (closed_) return;
        writePending();
    }

    void close() override {
        if (closed_) return file_->check();
        closed_ = true;
        std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
        quietErrors();
        std::string error = file_->error;
        if (error.empty()) {
            try {
                writePending();
            } catch (const WriteError& e) {
                error = e.why();
            }
        }
        for (Id& d : datasets_)
            if (d.reset() < 0 && error.empty()) error = failureReason();
        if (group_.reset() < 0 && error.empty()) error = failureReason();
        if (!error.empty()) file_->fail(error);
    }

    std::size_t rowsWritten() const override { return rows_ + flushed_; }
    std::size_t columns() const override { return columns_; }
    const std::string& path() const override { return path_; }

private:
    /// The rows held here to every column's dataset as its current chunk, encoded here and
    /// written whole (lib().H5Dwrite_chunk; a part-filled chunk is padded and written again once it
    /// fills), then the file flushed: in SWMR mode what is on disk is then a readable file. The
    /// encoding takes no lock: the runs of a sweep compress side by side, and only HDF5's calls
    /// are one at a time.
    void writePending() {
        if (pending_ == 0 || pending_ == flushed_) return;
        file_->check();
        for (std::size_t c = 0; c < columns_; ++c) {
            double* col = buffer_.data() + c * chunk_;
            std::fill(col + pending_, col + chunk_, 0.0);  // beyond the extent: never read
            if (!encoder_.encode(col, chunk_, encoded_[c])) file_->fail("zlib could not deflate a chunk of " + name_);
        }
        std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
        quietErrors();
        file_->check();
        file_->startAppending();
        const hsize_t offset = rows_, total = rows_ + pending_;
        for (std::size_t c = 0; c < columns_; ++c) {
            hid_t ds = datasets_[c];
            if (lib().H5Dset_extent(ds, &total) < 0 ||
                lib().H5Dwrite_chunk(ds, H5P_DEFAULT, 0, &offset, encoded_[c].size(), encoded_[c].data()) < 0)
                file_->fail(failureReason());
        }
        if (lib().H5Fflush(file_->file, H5F_SCOPE_GLOBAL) < 0) file_->fail(failureReason());
        flushed_ = pending_;
        if (pending_ == chunk_) rows_ += chunk_, pending_ = 0, flushed_ = 0;
    }

    std::shared_ptr<Hdf5File::Shared> file_;
    std::string path_, name_;
    std::size_t chunk_, columns_;
    Id group_;
    std::vector<Id> datasets_;
    std::vector<double> buffer_;  ///< column-major, chunk_ rows a column
    std::size_t rows_ = 0;     ///< rows in whole chunks written
    std::size_t pending_ = 0;  ///< rows of the current chunk held here
    std::size_t flushed_ = 0;  ///< of which already written (a flush wrote the chunk part-filled)
    ChunkEncoder encoder_;
    std::vector<std::vector<unsigned char>> encoded_;  ///< each column's chunk, encoded, to write
    bool closed_ = false;
};

constexpr unsigned kSwmrReadAttempts = 24;

/// `path` opened for reading: as a closed file, else as one a writer left in SWMR mode (a run
/// killed mid-write); InputError when neither opens.
Id openForReading(const std::string& path) {
    quietErrors();
    if (!std::filesystem::exists(path)) throw InputError(path, "no such file");
    Id f(lib().H5Fopen(path.c_str(), kAccReadOnly, H5P_DEFAULT), lib().H5Fclose);
    if (!f.ok()) {
        lib().H5Eclear2(H5E_DEFAULT);
        // A SWMR reader retries a metadata read whose checksum fails, sleeping twice as long each
        // time from 1 ns: HDF5's default of 100 tries never ends (a test hung 6 minutes on a file
        // killed inside its flush, 2026-12-25). 24 tries sleep 17 ms in all (measured on that
        // file: 26 took 0.07 s more): time for a live writer to finish an entry; a killed
        // writer's torn entry never heals.
        Id fapl(lib().H5Pcreate(lib().P_FILE_ACCESS), lib().H5Pclose);
        lib().H5Pset_metadata_read_attempts(fapl, kSwmrReadAttempts);
        f = Id(lib().H5Fopen(path.c_str(), kAccReadOnly | kAccSwmrRead, fapl), lib().H5Fclose);
    }
    if (!f.ok()) throw InputError(path, "not a readable HDF5 file (" + failureReason() + ")");
    return f;
}

}  // namespace

Hdf5File::Hdf5File(const std::string& path) : file_(std::make_shared<Shared>()) {
    std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    quietErrors();
    file_->path = path;
    Id fapl(lib().H5Pcreate(lib().P_FILE_ACCESS), lib().H5Pclose);
    lib().H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);  // SWMR needs the latest format
    errno = 0;
    file_->file = Id(lib().H5Fcreate(path.c_str(), kAccTruncate, H5P_DEFAULT, fapl), lib().H5Fclose);
    if (!file_->file.ok()) {
        const int err = errno;
        const std::string why = failureReason();
        throw WriteError(path, err ? std::strerror(err) : why);
    }
}

Hdf5File::~Hdf5File() {
    try {
        close();
    } catch (const std::exception&) {
    }
}

const std::string& Hdf5File::path() const { return file_->path; }

void Hdf5File::setText(const std::string& name, const std::string& text) {
    std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    file_->check();
    if (file_->appending) throw std::logic_error(file_->path + ": text '" + name + "' after the first row");
    if (!putText(file_->file, name, text)) file_->fail(failureReason());
}

std::unique_ptr<RowSink> Hdf5File::table(const std::string& group, const std::vector<ColumnInfo>& columns,
                                         std::size_t chunk_rows) {
    std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    file_->check();
    if (file_->appending) throw std::logic_error(file_->path + ": table '" + group + "' after the first row");
    return std::make_unique<Hdf5Table>(file_, group, columns, chunk_rows);
}

void Hdf5File::close() {
    std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    if (!file_->file.ok()) return file_->check();
    quietErrors();
    const herr_t rc = file_->file.reset();  // after a failure (sealed) it fails too: that one counts
    if (rc < 0 && file_->error.empty()) file_->error = failureReason();
    file_->check();
}

CsvTable readHdf5Table(const std::string& path, const std::string& group) {
    std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    const Id f = openForReading(path);
    if (lib().H5Lexists(f, group.c_str(), H5P_DEFAULT) <= 0) throw InputError(path, "no group '" + group + "'");
    const Id g(lib().H5Gopen2(f, group.c_str(), H5P_DEFAULT), lib().H5Gclose);
    if (!g.ok()) throw InputError(path, "group '" + group + "' does not open (" + failureReason() + ")");
    CsvTable t;
    t.file = path + ":/" + group;
    {
        const Id attr(lib().H5Aopen(g, "columns", H5P_DEFAULT), lib().H5Aclose);
        if (!attr.ok()) throw InputError(t.file, "no 'columns' attribute (not written by hydroleg)");
        const Id space(lib().H5Aget_space(attr), lib().H5Sclose);
        hsize_t n = 0;
        lib().H5Sget_simple_extent_dims(space, &n, nullptr);
        std::vector<char*> names(n, nullptr);
        const Id type = stringType();
        if (n && lib().H5Aread(attr, type, names.data()) < 0) throw InputError(t.file, "its 'columns' do not read");
        for (char* p : names) t.header.emplace_back(p ? p : ""), lib().H5free_memory(p);
    }
    std::size_t rows = std::numeric_limits<std::size_t>::max();
    for (const std::string& name : t.header) {
        const Id ds(lib().H5Dopen2(g, name.c_str(), H5P_DEFAULT), lib().H5Dclose);
        if (!ds.ok()) throw InputError(t.file, "no column '" + name + "'");
        const Id space(lib().H5Dget_space(ds), lib().H5Sclose);
        hsize_t n = 0;
        lib().H5Sget_simple_extent_dims(space, &n, nullptr);
        std::vector<double> col(n);
        if (n && lib().H5Dread(ds, lib().T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, col.data()) < 0)
            throw InputError(t.file + "/" + name + ": does not read (" + failureReason() + ")");
        rows = std::min<std::size_t>(rows, n);
        t.columns.push_back(std::move(col));
    }
    for (auto& c : t.columns) c.resize(rows);  // a killed run's columns: the rows all of them have
    return t;
}

std::optional<std::string> readHdf5Text(const std::string& path, const std::string& name) {
    std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    const Id f = openForReading(path);
    return getText(f, name);
}

void writeHdf5Text(const std::string& path, const std::string& name, const std::string& text) {
    std::lock_guard<std::recursive_mutex> lock(hdf5Lock());
    quietErrors();
    Id fapl(lib().H5Pcreate(lib().P_FILE_ACCESS), lib().H5Pclose);
    lib().H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    Id f(lib().H5Fopen(path.c_str(), kAccReadWrite, fapl), lib().H5Fclose);
    if (!f.ok()) throw WriteError(path, failureReason());
    if (!putText(f, name, text)) throw WriteError(path, failureReason());
    if (f.reset() < 0) throw WriteError(path, failureReason());
}

}  // namespace hydroleg
