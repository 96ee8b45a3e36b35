#include "observe/h5.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"

namespace sf::h5 {

namespace {
// HDF5 prints its own error stack by default; we report errors ourselves.
void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle()
  {
    if (id >= 0) close(id);
  }
};
} // namespace

File File::create_in_memory(const std::string &name)
{
  quiet();
  Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  if (fapl.id < 0 || H5Pset_fapl_core(fapl.id, 1 << 20, false) < 0)
    throw std::runtime_error("cannot set up an in-memory HDF5 file for " + name);
  const hid_t id = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id);
  if (id < 0) throw std::runtime_error("cannot create the in-memory HDF5 file for " + name);
  return File(id, name);
}

std::vector<char> File::image()
{
  if (H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush");
  const ssize_t size = H5Fget_file_image(id_, nullptr, 0);
  if (size < 0) fail("cannot size the file image");
  std::vector<char> bytes(static_cast<std::size_t>(size));
  if (H5Fget_file_image(id_, bytes.data(), bytes.size()) != size) fail("cannot copy the file image");
  return bytes;
}

File File::open_read(const std::string &path)
{
  quiet();
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error("cannot open HDF5 file " + path + " for reading");
  return File(id, path);
}

File::~File()
{
  if (id_ >= 0) H5Fclose(id_);
}

void File::fail(const std::string &what) const { throw std::runtime_error("HDF5 file " + path_ + ": " + what); }

void File::group(const std::string &name)
{
  Handle g{H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  if (g.id < 0) fail("cannot create group " + name);
}

template <class T> static void write_dataset(const File &f, hid_t type, const std::string &name, const std::vector<T> &v,
                                             std::vector<hsize_t> shape)
{
  if (shape.empty()) shape = {static_cast<hsize_t>(v.size())};
  Handle space{H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose};
  // One chunk holding the whole dataset, with a Fletcher-32 checksum: damaged data fails to read
  // instead of being resumed from.
  Handle create{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  if (!v.empty() && (H5Pset_chunk(create.id, static_cast<int>(shape.size()), shape.data()) < 0 || H5Pset_fletcher32(create.id) < 0))
    throw std::runtime_error("HDF5 file " + f.path() + ": cannot set up dataset " + name);
  Handle set{H5Dcreate2(f.id(), name.c_str(), type, space.id, H5P_DEFAULT, create.id, H5P_DEFAULT), H5Dclose};
  if (set.id < 0 || (!v.empty() && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0))
    throw std::runtime_error("HDF5 file " + f.path() + ": cannot write dataset " + name);
}

void File::write(const std::string &name, const std::vector<double> &v, std::vector<hsize_t> shape)
{
  write_dataset(*this, H5T_NATIVE_DOUBLE, name, v, std::move(shape));
}

void File::write(const std::string &name, const std::vector<std::int64_t> &v, std::vector<hsize_t> shape)
{
  write_dataset(*this, H5T_NATIVE_INT64, name, v, std::move(shape));
}

static void write_attribute(const File &f, const std::string &object, const std::string &name, hid_t type, const void *value)
{
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate_by_name(f.id(), object.c_str(), name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, type, value) < 0)
    throw std::runtime_error("HDF5 file " + f.path() + ": cannot write attribute " + object + "@" + name);
}

void File::attribute(const std::string &object, const std::string &name, double v)
{
  write_attribute(*this, object, name, H5T_NATIVE_DOUBLE, &v);
}

void File::attribute(const std::string &object, const std::string &name, std::int64_t v)
{
  write_attribute(*this, object, name, H5T_NATIVE_INT64, &v);
}

void File::attribute(const std::string &object, const std::string &name, const std::string &v)
{
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, v.empty() ? 1 : v.size());
  write_attribute(*this, object, name, type.id, v.empty() ? "" : v.c_str());
}

bool File::exists(const std::string &name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

bool File::has_attribute(const std::string &object, const std::string &name) const
{
  return H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

template <class T> static std::vector<T> read_dataset(const File &f, hid_t type, const std::string &name)
{
  Handle set{H5Dopen2(f.id(), name.c_str(), H5P_DEFAULT), H5Dclose};
  if (set.id < 0) throw std::runtime_error("HDF5 file " + f.path() + ": no dataset " + name);
  Handle space{H5Dget_space(set.id), H5Sclose};
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
  if (!v.empty() && H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw std::runtime_error("HDF5 file " + f.path() + ": cannot read dataset " + name);
  return v;
}

std::vector<double> File::read_doubles(const std::string &name) const { return read_dataset<double>(*this, H5T_NATIVE_DOUBLE, name); }
std::vector<std::int64_t> File::read_ints(const std::string &name) const
{
  return read_dataset<std::int64_t>(*this, H5T_NATIVE_INT64, name);
}

template <class T> static T read_scalar_attribute(const File &f, const std::string &object, const std::string &name, hid_t type)
{
  Handle attr{H5Aopen_by_name(f.id(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  T v{};
  if (attr.id < 0 || H5Aread(attr.id, type, &v) < 0)
    throw std::runtime_error("HDF5 file " + f.path() + ": no attribute " + object + "@" + name);
  return v;
}

double File::read_attribute_double(const std::string &object, const std::string &name) const
{
  return read_scalar_attribute<double>(*this, object, name, H5T_NATIVE_DOUBLE);
}

std::int64_t File::read_attribute_int(const std::string &object, const std::string &name) const
{
  return read_scalar_attribute<std::int64_t>(*this, object, name, H5T_NATIVE_INT64);
}

std::string File::read_attribute_string(const std::string &object, const std::string &name) const
{
  Handle attr{H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) fail("no attribute " + object + "@" + name);
  Handle type{H5Aget_type(attr.id), H5Tclose};
  if (H5Tis_variable_str(type.id) > 0) { // as h5py writes a Python str
    char *text = nullptr;
    if (H5Aread(attr.id, type.id, &text) < 0) fail("cannot read attribute " + object + "@" + name);
    std::string v = text ? text : "";
    H5free_memory(text);
    return v;
  }
  std::string v(H5Tget_size(type.id), '\0');
  if (H5Aread(attr.id, type.id, v.data()) < 0) fail("cannot read attribute " + object + "@" + name);
  return v.substr(0, v.find('\0'));
}

namespace {
[[noreturn]] void os_failure(const std::string &what, const std::string &path)
{
  throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

// Writes bytes to a new file and makes them durable; any failure throws with errno's text.
void write_durably(const std::string &path, const std::vector<char> &bytes)
{
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) os_failure("cannot create", path);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      const int saved = errno;
      ::close(fd);
      errno = saved;
      os_failure("cannot write", path);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    os_failure("cannot sync", path);
  }
  if (::close(fd) != 0) os_failure("cannot close", path);
}

// The rename is durable once the folder's entry is.
void sync_folder(const std::string &path)
{
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string folder = parent.empty() ? std::string(".") : parent.string();
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) os_failure("cannot open the folder of", path);
  const int status = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (status != 0) os_failure("cannot sync the folder of", path);
}
} // namespace

void write_atomically(const std::string &path, const std::function<void(File &)> &fill)
{
  std::vector<char> bytes;
  {
    File f = File::create_in_memory(path);
    fill(f);
    bytes = f.image();
  }
  const std::string tmp = path + ".tmp";
  try {
    write_durably(tmp, bytes);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) os_failure("cannot rename " + tmp + " to", path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  sync_folder(path);
}

void check_writable(const std::string &option, const std::string &path)
{
  const std::filesystem::path file(path);
  if (std::filesystem::is_directory(file)) throw InputError(option + " " + path + " is a folder: name a file");
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder)) throw InputError(option + " " + path + ": the folder " + folder.string() + " does not exist");
  if (::access(folder.c_str(), W_OK) != 0) throw InputError(option + " " + path + ": the folder " + folder.string() + " is not writable");
}

} // namespace sf::h5
