#include "granclock/hdf5_wrap.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/disk_space.hpp"
#include "granclock/errors.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>
#include <numeric>

namespace granclock::h5 {
namespace {

// What the error stack says: its innermost message, where the failure was detected, and
// whether any level blames a full disk or a checksum.
struct Hdf5Failure {
    std::string innermost;
    bool disk_full = false;
    bool size_limit = false;
    bool checksum = false;
};

herr_t note_level(unsigned n, const H5E_error2_t* error, void* data) {
    auto& failure = *static_cast<Hdf5Failure*>(data);
    const std::string desc = error->desc != nullptr ? error->desc : "";
    if (n == 0) failure.innermost = desc;
    // HDF5 reports a failed write(2) only as text: "errno = 28, error message = ...".
    if (desc.find("errno = " + std::to_string(ENOSPC) + ",") != std::string::npos)
        failure.disk_full = true;
    if (desc.find("errno = " + std::to_string(EFBIG) + ",") != std::string::npos)
        failure.size_limit = true;
    if (desc.find("checksum") != std::string::npos || desc.find("Fletcher32") != std::string::npos)
        failure.checksum = true;
    return 0;
}

Hdf5Failure take_failure() {
    Hdf5Failure failure;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, note_level, &failure);
    H5Eclear2(H5E_DEFAULT);
    return failure;
}

// Before main(): HDF5 prints nothing (its failures become exceptions), and it does not
// close files from an exit handler. After a write failed, that handler would retry the
// failed writes and crash; every file this program opens is closed by its Handle.
const bool kLibraryConfigured = [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
}();

Handle own(hid_t id, Handle::Closer close, const std::string& file, const std::string& object,
           const std::string& what) {
    if (id < 0) fail(file, object, what);
    return Handle(id, close);
}

void check(herr_t status, const std::string& file, const std::string& object,
           const std::string& what) {
    if (status < 0) fail(file, object, what);
}

// Fixed-length UTF-8 strings padded with NULs. Not variable-length ones: HDF5 never frees
// the heap space of a variable-length attribute that is replaced, so a file whose
// checkpoint is rewritten would grow without bound.
Handle text_type(std::size_t length, const std::string& file, const std::string& object) {
    Handle type = own(H5Tcopy(H5T_C_S1), H5Tclose, file, object, "cannot make a string type");
    check(H5Tset_size(type.get(), std::max<std::size_t>(length, 1)), file, object,
          "cannot make a string type");
    check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), file, object, "cannot make a string type");
    check(H5Tset_cset(type.get(), H5T_CSET_UTF8), file, object, "cannot make a string type");
    return type;
}

// Reads a string attribute or dataset through `read(memory_type, buffer)`.
template <class Read>
std::string read_text(hid_t stored_type, const std::string& file, const std::string& object,
                      Read read) {
    if (H5Tget_class(stored_type) != H5T_STRING || H5Tis_variable_str(stored_type) != 0)
        fail(file, object, "is not a fixed-length string");
    std::string value(H5Tget_size(stored_type), '\0');
    Handle type = text_type(value.size(), file, object);
    check(read(type.get(), value.data()), file, object, "cannot read the string");
    return value.substr(0, value.find('\0'));
}

Handle simple_space(const std::vector<hsize_t>& shape, const std::vector<hsize_t>& max_shape,
                    const std::string& file, const std::string& object) {
    return own(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), max_shape.data()),
               H5Sclose, file, object, "cannot make a dataspace");
}

// The fill value of numeric datasets: what a chunk reads as when the chunk index no
// longer finds it (the 1.8 format's index has no checksum). No sample takes it: as a
// double or float it is a NaN with a payload of its own, as an integer a large negative
// number, as a byte 255 (species are 0 or 1).
std::vector<unsigned char> missing_chunk_pattern(std::size_t element_size) {
    std::uint64_t bits = element_size == 8   ? 0xFFF8DEADBEEF0001ULL
                         : element_size == 4 ? 0xFFC0BEEFULL
                                             : ~0ULL;
    std::vector<unsigned char> pattern(element_size);
    std::memcpy(pattern.data(), &bits, std::min(element_size, sizeof bits));
    return pattern;
}

bool holds_pattern(const void* data, std::size_t elements, std::size_t element_size) {
    const std::vector<unsigned char> pattern = missing_chunk_pattern(element_size);
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < elements; ++i)
        if (std::memcmp(bytes + i * element_size, pattern.data(), element_size) == 0) return true;
    return false;
}

// Chunked layout of `chunk` with the given compression and, last in the pipeline so that
// it is the first check on reading, a Fletcher-32 checksum of each chunk. Numbers get
// the missing-chunk fill value.
Handle chunked_properties(hid_t type, const std::vector<hsize_t>& chunk, int deflate_level,
                          const std::string& file, const std::string& object) {
    Handle properties = own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, file, object,
                            "cannot make dataset properties");
    const hid_t p = properties.get();
    check(H5Pset_chunk(p, static_cast<int>(chunk.size()), chunk.data()), file, object,
          "cannot set the chunk shape");
    if (deflate_level > 0) {
        check(H5Pset_shuffle(p), file, object, "cannot set the shuffle filter");
        check(H5Pset_deflate(p, static_cast<unsigned>(deflate_level)), file, object,
              "cannot set deflate compression");
    }
    check(H5Pset_fletcher32(p), file, object, "cannot set the checksum filter");
    const H5T_class_t kind = H5Tget_class(type);
    if (kind == H5T_INTEGER || kind == H5T_FLOAT) {
        const std::vector<unsigned char> fill = missing_chunk_pattern(H5Tget_size(type));
        check(H5Pset_fill_value(p, type, fill.data()), file, object, "cannot set the fill value");
    }
    return properties;
}

} // namespace

Handle& Handle::operator=(Handle&& other) noexcept {
    if (this != &other) {
        reset();
        id_ = std::exchange(other.id_, H5I_INVALID_HID);
        close_ = other.close_;
    }
    return *this;
}

void Handle::reset() {
    if (id_ >= 0) close_(id_);
    id_ = H5I_INVALID_HID;
}

void fail(const std::string& file, const std::string& object, const std::string& what) {
    const Hdf5Failure failure = take_failure();
    if (failure.disk_full)
        throw RunError(folder_of(file) + ": the disk is full (while writing " + file + ")");
    if (failure.size_limit)
        throw RunError(file + ": the file size limit of this process is reached");
    if (failure.checksum)
        throw DamagedFile(file + ": " + object +
                          ": damaged: its checksum does not match what was written");
    throw RunError(file + ": " + object + ": " + what +
                   (failure.innermost.empty() ? "" : " (" + failure.innermost + ")"));
}

template <>
hid_t native_type<double>() {
    return H5T_NATIVE_DOUBLE;
}
template <>
hid_t native_type<float>() {
    return H5T_NATIVE_FLOAT;
}
template <>
hid_t native_type<std::int32_t>() {
    return H5T_NATIVE_INT32;
}
template <>
hid_t native_type<std::int64_t>() {
    return H5T_NATIVE_INT64;
}
template <>
hid_t native_type<std::uint8_t>() {
    return H5T_NATIVE_UINT8;
}
template <>
hid_t native_type<std::uint64_t>() {
    return H5T_NATIVE_UINT64;
}

// ---- Group ---------------------------------------------------------------------------

Group::Group(Handle handle, std::string file, std::string path)
    : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)) {}

Group Group::create_file(const std::string& path) {
    Handle access =
        own(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "/", "cannot make file access properties");
    // The 1.8 format's object headers carry checksums of their own: attributes and the
    // file's structure are checked on reading as the datasets' contents are. Not the 1.10
    // format, whose checksummed chunk indexes come with a flag that makes the file of a
    // killed run unreadable until cleared (h5clear).
    check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST), path, "/",
          "cannot choose the file format");
    return Group(own(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
                     path, "/", "cannot create the file"),
                 path, "/");
}

void write_file_atomically(const std::string& path,
                           const std::function<void(const Group& root)>& fill) {
    write_atomically(path, [&](const std::string& partial) {
        {
            const Group root = Group::create_file(partial);
            fill(root);
            root.flush_file();
        }
        if (H5Fis_hdf5(partial.c_str()) <= 0)
            throw RunError(partial + ": the file did not read back after writing");
        Group::open_file(partial, false);
    });
}

Group Group::open_file(const std::string& path, bool writable) {
    const unsigned flags = writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY;
    return Group(
        own(H5Fopen(path.c_str(), flags, H5P_DEFAULT), H5Fclose, path, "/", "cannot open the file"),
        path, "/");
}

Group Group::create_group(const std::string& name) const {
    const std::string path = path_of(name);
    return Group(own(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Gclose, file_, path, "cannot create the group"),
                 file_, path);
}

Group Group::open_group(const std::string& name) const {
    const std::string path = path_of(name);
    return Group(own(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose, file_, path,
                     "cannot open the group"),
                 file_, path);
}

Group Group::open_or_create_group(const std::string& name) const {
    return contains(name) ? open_group(name) : create_group(name);
}

bool Group::contains(const std::string& name) const {
    const htri_t found = H5Lexists(id(), name.c_str(), H5P_DEFAULT);
    if (found < 0) fail(path_of(name), "cannot look the object up");
    return found > 0;
}

bool Group::has_attribute(const std::string& name) const {
    const htri_t found = H5Aexists(id(), name.c_str());
    if (found < 0) fail(path_ + "@" + name, "cannot look the attribute up");
    return found > 0;
}

void Group::flush_file() const {
    check(H5Fflush(id(), H5F_SCOPE_GLOBAL), file_, path_, "cannot flush the file");
}

std::string Group::path_of(const std::string& name) const {
    return path_ == "/" ? "/" + name : path_ + "/" + name;
}

hid_t Group::create_attribute(const std::string& name, hid_t type, Handle& attribute) const {
    const std::string object = path_ + "@" + name;
    Handle space = own(H5Screate(H5S_SCALAR), H5Sclose, file_, object, "cannot make a dataspace");
    attribute = own(H5Acreate2(id(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose, file_, object, "cannot create the attribute");
    return attribute.get();
}

Handle Group::open_attribute(const std::string& name) const {
    return own(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose, file_, path_ + "@" + name,
               "cannot open the attribute");
}

template <class T>
void Group::set_number(const std::string& name, T value) const {
    Handle attribute;
    if (has_attribute(name))
        attribute = open_attribute(name);
    else
        create_attribute(name, native_type<T>(), attribute);
    check(H5Awrite(attribute.get(), native_type<T>(), &value), file_, path_ + "@" + name,
          "cannot write the attribute");
}

template <class T>
T Group::number(const std::string& name) const {
    T value{};
    Handle attribute = open_attribute(name);
    check(H5Aread(attribute.get(), native_type<T>(), &value), file_, path_ + "@" + name,
          "cannot read the attribute as a number");
    return value;
}

template void Group::set_number<double>(const std::string&, double) const;
template void Group::set_number<std::int64_t>(const std::string&, std::int64_t) const;
template void Group::set_number<std::uint64_t>(const std::string&, std::uint64_t) const;
template double Group::number<double>(const std::string&) const;
template std::int64_t Group::number<std::int64_t>(const std::string&) const;
template std::uint64_t Group::number<std::uint64_t>(const std::string&) const;

void Group::set_text(const std::string& name, const std::string& value) const {
    const std::string object = path_ + "@" + name;
    Handle type = text_type(value.size(), file_, object);
    Handle attribute;
    if (has_attribute(name)) {
        attribute = open_attribute(name);
        Handle stored = own(H5Aget_type(attribute.get()), H5Tclose, file_, object,
                            "cannot read the attribute's type");
        // Same length: rewritten in place. Another length needs a new attribute, and HDF5
        // does not always reuse the old one's space: text rewritten often keeps one length.
        if (H5Tget_size(stored.get()) != H5Tget_size(type.get())) {
            attribute.reset();
            check(H5Adelete(id(), name.c_str()), file_, object, "cannot replace the attribute");
        }
    }
    if (attribute.get() < 0) create_attribute(name, type.get(), attribute);
    check(H5Awrite(attribute.get(), type.get(), value.c_str()), file_, object,
          "cannot write the attribute");
}

namespace {

// A new attribute of `count` elements of `type` holding `data`.
void write_array_attribute(const Group& group, const std::string& name, hid_t type,
                           std::size_t count, const void* data) {
    const std::string object = group.path_of(name);
    const std::vector<hsize_t> shape{count};
    Handle space = simple_space(shape, shape, group.file(), object);
    Handle attribute =
        own(H5Acreate2(group.id(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose, group.file(), object, "cannot create the attribute");
    check(H5Awrite(attribute.get(), type, data), group.file(), object,
          "cannot write the attribute");
}

} // namespace

template <class T>
void Group::set_numbers(const std::string& name, const std::vector<T>& values) const {
    write_array_attribute(*this, name, native_type<T>(), values.size(), values.data());
}

template void Group::set_numbers<std::int32_t>(const std::string&,
                                               const std::vector<std::int32_t>&) const;
template void Group::set_numbers<double>(const std::string&, const std::vector<double>&) const;

void Group::set_texts(const std::string& name, const std::vector<std::string>& values) const {
    std::size_t longest = 1;
    for (const std::string& v : values)
        longest = std::max(longest, v.size());
    std::string packed(longest * values.size(), '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
        packed.replace(i * longest, values[i].size(), values[i]);
    Handle type = text_type(longest, file_, path_ + "@" + name);
    write_array_attribute(*this, name, type.get(), values.size(), packed.data());
}

std::string Group::text(const std::string& name) const {
    const std::string object = path_ + "@" + name;
    Handle attribute = open_attribute(name);
    Handle stored = own(H5Aget_type(attribute.get()), H5Tclose, file_, object,
                        "cannot read the attribute's type");
    return read_text(stored.get(), file_, object, [&](hid_t type, char* buffer) {
        return H5Aread(attribute.get(), type, buffer);
    });
}

// ---- Dataset -------------------------------------------------------------------------

Dataset::Dataset(Handle handle, std::string file, std::string path)
    : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)) {
    Handle space =
        own(H5Dget_space(handle_.get()), H5Sclose, file_, path_, "cannot read the dataset's shape");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail("cannot read the dataset's shape");
    shape_.resize(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), shape_.data(), nullptr);
}

Dataset Dataset::create_rows(const Group& parent, const std::string& name, hid_t type,
                             const std::vector<hsize_t>& row_shape, const RowStorage& storage) {
    const std::string path = parent.path_of(name);
    std::vector<hsize_t> shape{0}, max_shape{H5S_UNLIMITED}, chunk{storage.chunk_rows};
    for (const hsize_t extent : row_shape) {
        shape.push_back(extent);
        max_shape.push_back(extent);
        chunk.push_back(extent);
    }
    Handle space = simple_space(shape, max_shape, parent.file(), path);
    Handle properties = chunked_properties(type, chunk, storage.deflate_level, parent.file(), path);
    return Dataset(own(H5Dcreate2(parent.id(), name.c_str(), type, space.get(), H5P_DEFAULT,
                                  properties.get(), H5P_DEFAULT),
                       H5Dclose, parent.file(), path, "cannot create the dataset"),
                   parent.file(), path);
}

void Dataset::write_array_raw(const Group& parent, const std::string& name,
                              const std::vector<hsize_t>& shape, const void* data, hid_t type) {
    const std::string path = parent.path_of(name);
    if (parent.contains(name)) {
        Dataset existing = open(parent, name);
        if (existing.shape_ == shape) return existing.write_all_raw(data, type);
        check(H5Ldelete(parent.id(), name.c_str(), H5P_DEFAULT), parent.file(), path,
              "cannot replace the dataset");
    }
    Handle space = simple_space(shape, shape, parent.file(), path);
    // A chunk cannot be empty: an array with no elements has nothing to check either.
    const bool empty = std::find(shape.begin(), shape.end(), hsize_t{0}) != shape.end();
    Handle properties = empty ? Handle(H5Pcopy(H5P_DATASET_CREATE_DEFAULT), H5Pclose)
                              : chunked_properties(type, shape, 0, parent.file(), path);
    Dataset created(own(H5Dcreate2(parent.id(), name.c_str(), type, space.get(), H5P_DEFAULT,
                                   properties.get(), H5P_DEFAULT),
                        H5Dclose, parent.file(), path, "cannot create the dataset"),
                    parent.file(), path);
    created.write_all_raw(data, type);
}

void Dataset::write_text(const Group& parent, const std::string& name, const std::string& value) {
    const std::string path = parent.path_of(name);
    Handle type = text_type(value.size(), parent.file(), path);
    const std::vector<hsize_t> one{1};
    Handle space = simple_space(one, one, parent.file(), path);
    Handle properties = chunked_properties(type.get(), one, 0, parent.file(), path);
    // A string of another length needs a type of another size: the old dataset goes.
    if (parent.contains(name))
        check(H5Ldelete(parent.id(), name.c_str(), H5P_DEFAULT), parent.file(), path,
              "cannot replace the dataset");
    Handle dataset = own(H5Dcreate2(parent.id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                    properties.get(), H5P_DEFAULT),
                         H5Dclose, parent.file(), path, "cannot create the dataset");
    check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()),
          parent.file(), path, "cannot write the dataset");
}

std::string Dataset::read_text(const Group& parent, const std::string& name) {
    const Dataset dataset = open(parent, name);
    // One string: a scalar (files of format 1.1 and before) or a single element.
    if (!(dataset.shape_.empty() || dataset.shape_ == std::vector<hsize_t>{1}))
        dataset.fail("holds more than one string");
    Handle stored = own(H5Dget_type(dataset.handle_.get()), H5Tclose, parent.file(), dataset.path_,
                        "cannot read the dataset's type");
    return h5::read_text(stored.get(), parent.file(), dataset.path_, [&](hid_t type, char* out) {
        return H5Dread(dataset.handle_.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out);
    });
}

void Dataset::write_texts(const Group& parent, const std::string& name,
                          const std::vector<std::string>& values) {
    const std::string path = parent.path_of(name);
    std::size_t width = 1;
    for (const auto& v : values)
        width = std::max(width, v.size());
    std::string buffer(values.size() * width, '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
        buffer.replace(i * width, values[i].size(), values[i]);
    Handle type = text_type(width, parent.file(), path);
    const std::vector<hsize_t> shape{values.size()};
    Handle space = simple_space(shape, shape, parent.file(), path);
    Handle dataset = own(H5Dcreate2(parent.id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                    H5P_DEFAULT, H5P_DEFAULT),
                         H5Dclose, parent.file(), path, "cannot create the dataset");
    if (!values.empty())
        check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
              parent.file(), path, "cannot write the dataset");
}

std::vector<std::string> Dataset::read_texts(const Group& parent, const std::string& name) {
    const Dataset dataset = open(parent, name);
    Handle stored = own(H5Dget_type(dataset.handle_.get()), H5Tclose, parent.file(), dataset.path_,
                        "cannot read the dataset's type");
    if (H5Tget_class(stored.get()) != H5T_STRING || H5Tis_variable_str(stored.get()) != 0 ||
        dataset.shape_.size() != 1)
        dataset.fail("is not a column of fixed-length strings");
    const std::size_t width = H5Tget_size(stored.get());
    std::string buffer(dataset.rows() * width, '\0');
    Handle type = text_type(width, parent.file(), dataset.path_);
    if (dataset.rows() > 0)
        check(H5Dread(dataset.handle_.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                      buffer.data()),
              parent.file(), dataset.path_, "cannot read the dataset");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < dataset.rows(); ++i) {
        const std::string cell = buffer.substr(i * width, width);
        out.push_back(cell.substr(0, cell.find('\0')));
    }
    return out;
}

Dataset Dataset::open(const Group& parent, const std::string& name) {
    const std::string path = parent.path_of(name);
    return Dataset(own(H5Dopen2(parent.id(), name.c_str(), H5P_DEFAULT), H5Dclose, parent.file(),
                       path, "cannot open the dataset"),
                   parent.file(), path);
}

hsize_t Dataset::row_size() const {
    if (shape_.empty()) return 1;
    return std::accumulate(shape_.begin() + 1, shape_.end(), hsize_t{1}, std::multiplies<>());
}

void Dataset::write_all_raw(const void* data, hid_t type) const {
    // An empty std::vector's data() may be null, which HDF5 refuses even for no elements.
    if (std::accumulate(shape_.begin(), shape_.end(), hsize_t{1}, std::multiplies<>()) == 0) return;
    check(H5Dwrite(handle_.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file_, path_,
          "cannot write the dataset");
}

Handle Dataset::select_rows(hsize_t first, hsize_t count) const {
    Handle space =
        own(H5Dget_space(handle_.get()), H5Sclose, file_, path_, "cannot read the dataset's shape");
    std::vector<hsize_t> start(shape_.size(), 0), extent = shape_;
    start[0] = first;
    extent[0] = count;
    check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, extent.data(),
                              nullptr),
          file_, path_, "cannot select rows");
    return space;
}

void Dataset::append_raw(const void* data, hsize_t count, hid_t type) {
    if (count == 0) return;
    const hsize_t first = rows();
    std::vector<hsize_t> grown = shape_;
    grown[0] += count;
    check(H5Dset_extent(handle_.get(), grown.data()), file_, path_, "cannot extend the dataset");
    shape_ = grown;
    Handle file_space = select_rows(first, count);
    std::vector<hsize_t> memory_shape = shape_;
    memory_shape[0] = count;
    Handle memory_space = simple_space(memory_shape, memory_shape, file_, path_);
    check(H5Dwrite(handle_.get(), type, memory_space.get(), file_space.get(), H5P_DEFAULT, data),
          file_, path_, "cannot append rows");
}

void Dataset::truncate(hsize_t rows_kept) {
    if (rows_kept >= rows()) return;
    std::vector<hsize_t> shrunk = shape_;
    shrunk[0] = rows_kept;
    check(H5Dset_extent(handle_.get(), shrunk.data()), file_, path_, "cannot shrink the dataset");
    shape_ = shrunk;
}

void Dataset::read_raw(void* out, hsize_t first, hsize_t count, hid_t type) const {
    if (shape_.empty()) fail("holds a single value, not rows");
    if (first + count > rows())
        fail("rows " + std::to_string(first) + " to " + std::to_string(first + count) +
             " asked, the dataset holds " + std::to_string(rows()));
    if (count == 0) return;
    Handle file_space = select_rows(first, count);
    std::vector<hsize_t> memory_shape = shape_;
    memory_shape[0] = count;
    Handle memory_space = simple_space(memory_shape, memory_shape, file_, path_);
    check(H5Dread(handle_.get(), type, memory_space.get(), file_space.get(), H5P_DEFAULT, out),
          file_, path_, "cannot read rows");
    if (holds_pattern(out, count * row_size(), H5Tget_size(type)))
        throw DamagedFile(file_ + ": " + path_ +
                          ": damaged: part of it is missing from the file's "
                          "index");
}

void Dataset::read_through() const {
    if (shape_.empty() || rows() == 0) return;
    Handle stored = own(H5Dget_type(handle_.get()), H5Tclose, file_, path_, "cannot read its type");
    Handle native = own(H5Tget_native_type(stored.get(), H5T_DIR_ASCEND), H5Tclose, file_, path_,
                        "cannot read its type");
    const std::size_t row_bytes = row_size() * H5Tget_size(native.get());
    const hsize_t block =
        std::max<hsize_t>(1, (std::size_t{1} << 22) / std::max<std::size_t>(1, row_bytes));
    std::vector<unsigned char> buffer(block * row_bytes);
    for (hsize_t first = 0; first < rows(); first += block)
        read_raw(buffer.data(), first, std::min(block, rows() - first), native.get());
}

} // namespace granclock::h5
