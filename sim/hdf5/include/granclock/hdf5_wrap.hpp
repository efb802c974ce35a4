// Small RAII layer over the HDF5 C API: owned identifiers, groups with attributes, and
// datasets of rows that grow along their first dimension. Every failure becomes a
// RunError naming the file and the object; HDF5's own error printing is off for the whole
// program. Every dataset carries a Fletcher-32 checksum and every file HDF5's metadata
// checksums, so damage is reported, never read as data. Shared by the libraries that
// write HDF5 files (run files, the flux model's files); not part of their public headers.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace granclock::h5 {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
  public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer close) : id_(id), close_(close) {}
    Handle(Handle&& other) noexcept
        : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
    Handle& operator=(Handle&& other) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    hid_t get() const { return id_; }
    void reset();

  private:
    hid_t id_ = H5I_INVALID_HID;
    Closer close_ = nullptr;
};

// Throws RunError "<file>: <object>: <what> (<innermost HDF5 message>)", or, when HDF5
// failed because the disk is full or a checksum does not match, a message saying that.
[[noreturn]] void fail(const std::string& file, const std::string& object, const std::string& what);

// The memory type HDF5 uses for a C++ element type.
template <class T>
hid_t native_type();

// A group (or a file's root group) and where it is, for error messages.
class Group {
  public:
    Group(Handle handle, std::string file, std::string path);

    static Group create_file(const std::string& path);
    static Group open_file(const std::string& path, bool writable);
    Group create_group(const std::string& name) const;
    Group open_group(const std::string& name) const;
    Group open_or_create_group(const std::string& name) const;

    bool contains(const std::string& name) const;
    bool has_attribute(const std::string& name) const;
    std::vector<std::string> attribute_names() const;
    void flush_file() const;

    // Attributes are replaced when they exist already.
    template <class T>
    void set_number(const std::string& name, T value) const;
    void set_text(const std::string& name, const std::string& value) const;
    // One-dimensional attributes, created anew (for files written once, as exports are).
    template <class T>
    void set_numbers(const std::string& name, const std::vector<T>& values) const;
    void set_texts(const std::string& name, const std::vector<std::string>& values) const;
    template <class T>
    T number(const std::string& name) const;
    std::string text(const std::string& name) const;

    hid_t id() const { return handle_.get(); }
    const std::string& file() const { return file_; }
    std::string path_of(const std::string& name) const;
    [[noreturn]] void fail(const std::string& object, const std::string& what) const {
        h5::fail(file_, object, what);
    }

  private:
    hid_t create_attribute(const std::string& name, hid_t type, Handle& attribute) const;
    Handle open_attribute(const std::string& name) const;
    Handle handle_;
    std::string file_;
    std::string path_;
};

// Writes the HDF5 file `path` under its partial name (granclock/atomic_file.hpp) and
// renames it only when whole: `fill` writes into the root; the file is then flushed, so
// that a full disk fails here and not silently when the file closes, closed, and opened
// again to check that it reads. On failure no file is left at `path` and it throws.
void write_file_atomically(const std::string& path,
                           const std::function<void(const Group& root)>& fill);

// How a dataset of rows is stored: chunks of `chunk_rows` rows, optionally
// deflate-compressed (with the shuffle filter, which helps floats compress).
struct RowStorage {
    hsize_t chunk_rows = 4096;
    int deflate_level = 0; // 0: not compressed
};

// A dataset whose first dimension counts rows; a row has shape row_shape.
class Dataset {
  public:
    // Extendible along the rows, starting empty.
    static Dataset create_rows(const Group& parent, const std::string& name, hid_t type,
                               const std::vector<hsize_t>& row_shape, const RowStorage& storage);
    // Fixed shape, one chunk; rewritten in place when it exists with the same shape.
    // A shape with no elements makes an empty dataset and `data` is not read.
    template <class T>
    static void write_array(const Group& parent, const std::string& name,
                            const std::vector<hsize_t>& shape, const T* data) {
        write_array_raw(parent, name, shape, data, native_type<T>());
    }
    // A single string (no size limit, unlike an attribute's), stored as a dataset of one
    // element so that it can carry a checksum. An existing one is replaced.
    static void write_text(const Group& parent, const std::string& name, const std::string& value);
    static std::string read_text(const Group& parent, const std::string& name);
    // A column of strings: fixed-length, as long as the longest (h5py reads them as bytes).
    static void write_texts(const Group& parent, const std::string& name,
                            const std::vector<std::string>& values);
    static std::vector<std::string> read_texts(const Group& parent, const std::string& name);
    static Dataset open(const Group& parent, const std::string& name);

    hsize_t rows() const { return shape_.empty() ? 0 : shape_[0]; }
    hsize_t row_size() const; // elements in one row
    const std::vector<hsize_t>& shape() const { return shape_; }
    const std::string& path() const { return path_; }

    template <class T>
    void append(const T* data, hsize_t count) {
        append_raw(data, count, native_type<T>());
    }
    void truncate(hsize_t rows);
    template <class T>
    std::vector<T> read(hsize_t first, hsize_t count) const {
        std::vector<T> out(count * row_size());
        read_raw(out.data(), first, count, native_type<T>());
        return out;
    }
    template <class T>
    std::vector<T> read_all() const {
        return read<T>(0, rows());
    }
    // Reads every row once, 4 MiB at a time, and keeps nothing: a damaged chunk throws
    // DamagedFile (its checksum, or the chunk index's loss).
    void read_through() const;

  private:
    Dataset(Handle handle, std::string file, std::string path);
    static void write_array_raw(const Group& parent, const std::string& name,
                                const std::vector<hsize_t>& shape, const void* data, hid_t type);
    void write_all_raw(const void* data, hid_t type) const;
    void append_raw(const void* data, hsize_t count, hid_t type);
    void read_raw(void* out, hsize_t first, hsize_t count, hid_t type) const;
    Handle select_rows(hsize_t first, hsize_t count) const; // file space, rows selected
    [[noreturn]] void fail(const std::string& what) const { h5::fail(file_, path_, what); }

    Handle handle_;
    std::string file_;
    std::string path_;
    std::vector<hsize_t> shape_;
};

} // namespace granclock::h5
