#pragma once
// Minimal HDF5 helpers (serial access, one file per realisation): RAII handles, datasets of
// doubles/integers with explicit shapes, scalar and string attributes. Failures throw
// std::runtime_error naming the file and the object.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sf::h5 {

class File {
public:
  // A file built in memory (HDF5's core driver, no backing store): image() returns its bytes,
  // so that the caller does every disk write itself and sees every error.
  static File create_in_memory(const std::string &name);
  std::vector<char> image();
  static File open_read(const std::string &path);
  File(File &&o) noexcept : id_(o.id_), path_(std::move(o.path_)) { o.id_ = -1; }
  ~File();
  hid_t id() const { return id_; }
  const std::string &path() const { return path_; }

  void group(const std::string &name);
  void write(const std::string &name, const std::vector<double> &v, std::vector<hsize_t> shape = {});
  void write(const std::string &name, const std::vector<std::int64_t> &v, std::vector<hsize_t> shape = {});
  void attribute(const std::string &object, const std::string &name, double v);
  void attribute(const std::string &object, const std::string &name, std::int64_t v);
  void attribute(const std::string &object, const std::string &name, const std::string &v);

  bool exists(const std::string &name) const;
  bool has_attribute(const std::string &object, const std::string &name) const;
  std::vector<double> read_doubles(const std::string &name) const;
  std::vector<std::int64_t> read_ints(const std::string &name) const;
  double read_attribute_double(const std::string &object, const std::string &name) const;
  std::int64_t read_attribute_int(const std::string &object, const std::string &name) const;
  std::string read_attribute_string(const std::string &object, const std::string &name) const;

private:
  File(hid_t id, std::string path) : id_(id), path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string &what) const;
  hid_t id_;
  std::string path_;
};

// Writes a whole file at path atomically and durably: fill() builds the file in memory, its bytes
// go to path.tmp, which is fsync'ed and then renamed over path (and the folder fsync'ed). A kill,
// a full disk or an I/O error never leaves a half-written file under the final name: on any
// failure path.tmp is removed, path keeps its previous content, and a runtime_error names the
// step and the operating system's reason.
void write_atomically(const std::string &path, const std::function<void(File &)> &fill);
// Checks, before any work, that write_atomically can write path: it is not a folder, and its
// folder exists and is writable. Throws InputError naming `option` (e.g. "-output") and the problem.
void check_writable(const std::string &option, const std::string &path);

} // namespace sf::h5
