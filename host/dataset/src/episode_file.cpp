#include "turner/dataset/episode_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace turner::dataset {
namespace {

// An HDF5 identifier closed when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }  // NOLINT: used where HDF5 wants an hid_t
  [[nodiscard]] bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Failure(what);
}

// Every object is created without modification times, for byte-identical files.
Handle object_properties(hid_t class_id) {
  Handle p(H5Pcreate(class_id), H5Pclose);
  if (class_id != H5P_FILE_CREATE) check(H5Pset_obj_track_times(p, 0), "setting object properties");
  return p;
}

void attribute(hid_t where, const char* name, hid_t type, const void* value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) throw Failure(std::string("creating attribute ") + name);
  check(H5Awrite(a, type, value), std::string("writing attribute ") + name);
}

void attribute(hid_t where, const char* name, double value) { attribute(where, name, H5T_NATIVE_DOUBLE, &value); }
void attribute(hid_t where, const char* name, int value) { attribute(where, name, H5T_NATIVE_INT, &value); }
void attribute(hid_t where, const char* name, std::uint64_t value) {
  attribute(where, name, H5T_NATIVE_UINT64, &value);
}
void attribute(hid_t where, const char* name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type, value.size() + 1), "string type");
  attribute(where, name, type, value.c_str());
}

Handle group(hid_t parent, const char* name) {
  const Handle properties = object_properties(H5P_GROUP_CREATE);
  Handle g(H5Gcreate2(parent, name, H5P_DEFAULT, properties, H5P_DEFAULT), H5Gclose);
  if (!g.valid()) throw Failure(std::string("creating group ") + name);
  return g;
}

void dataset(hid_t parent, const char* name, hid_t file_type, hid_t memory_type, const std::vector<hsize_t>& dims,
             const void* data) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  const Handle properties = object_properties(H5P_DATASET_CREATE);
  Handle d(H5Dcreate2(parent, name, file_type, space, H5P_DEFAULT, properties, H5P_DEFAULT), H5Dclose);
  if (!d.valid()) throw Failure(std::string("creating dataset ") + name);
  check(H5Dwrite(d, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), std::string("writing dataset ") + name);
}

void write_arm(hid_t file, const char* name, const std::vector<control::ArmResponse>& samples) {
  const Handle g = group(file, name);
  const std::vector<hsize_t> dims = {samples.size(), kJointCount};
  std::vector<float> values(samples.size() * kJointCount);
  const auto write = [&](const char* field, auto member) {
    for (std::size_t k = 0; k < samples.size(); ++k) {
      for (std::size_t i = 0; i < kJointCount; ++i) values[k * kJointCount + i] = (samples[k].*member)[i];
    }
    dataset(g, field, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, dims, values.data());
  };
  write("theta", &control::ArmResponse::theta);
  write("omega", &control::ArmResponse::omega);
  write("tau", &control::ArmResponse::tau);
}

void write_image(hid_t parent, const char* name, const vision::Image& image) {
  const std::vector<hsize_t> dims = {static_cast<hsize_t>(image.height), static_cast<hsize_t>(image.width), 3};
  dataset(parent, name, H5T_STD_U8LE, H5T_NATIVE_UINT8, dims, image.rgb.data());
}

const char* source_name(EpisodeSource s) { return s == EpisodeSource::demonstration ? "demonstration" : "autonomous"; }

Handle open_attribute(hid_t where, const char* name) {
  if (H5Aexists(where, name) <= 0) throw Failure(std::string("missing attribute ") + name);
  Handle a(H5Aopen(where, name, H5P_DEFAULT), H5Aclose);
  if (!a.valid()) throw Failure(std::string("cannot open attribute ") + name);
  return a;
}

template <typename T>
T read_number(hid_t where, const char* name, hid_t memory_type) {
  const Handle a = open_attribute(where, name);
  T v{};
  check(H5Aread(a, memory_type, &v), std::string("reading attribute ") + name);
  return v;
}

double read_double(hid_t where, const char* name) { return read_number<double>(where, name, H5T_NATIVE_DOUBLE); }
int read_int(hid_t where, const char* name) { return read_number<int>(where, name, H5T_NATIVE_INT); }
std::uint64_t read_u64(hid_t where, const char* name) {
  return read_number<std::uint64_t>(where, name, H5T_NATIVE_UINT64);
}

std::string read_string(hid_t where, const char* name) {
  const Handle a = open_attribute(where, name);
  Handle type(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(type) != H5T_STRING) throw Failure(std::string("attribute ") + name + " is not a string");
  std::string v(H5Tget_size(type), '\0');
  check(H5Aread(a, type, v.data()), std::string("reading attribute ") + name);
  v.resize(v.find('\0') == std::string::npos ? v.size() : v.find('\0'));
  return v;
}

std::vector<hsize_t> dimensions(hid_t d) {
  Handle space(H5Dget_space(d), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

std::vector<control::ArmResponse> read_arm(hid_t file, const char* name) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) throw Failure(std::string("missing group /") + name);
  Handle g(H5Gopen2(file, name, H5P_DEFAULT), H5Gclose);
  std::vector<control::ArmResponse> samples;
  bool first = true;
  const auto read = [&](const char* field, auto member) {
    const std::string where = std::string("/") + name + "/" + field;
    if (H5Lexists(g, field, H5P_DEFAULT) <= 0) throw Failure("missing dataset " + where);
    Handle d(H5Dopen2(g, field, H5P_DEFAULT), H5Dclose);
    const auto dims = dimensions(d);
    if (dims.size() != 2 || dims[1] != kJointCount) throw Failure(where + " is not [samples, 8]");
    if (first) samples.resize(dims[0]);
    first = false;
    if (samples.size() != dims[0]) throw Failure(where + " has a different length from theta");
    std::vector<float> values(dims[0] * kJointCount);
    check(H5Dread(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "reading " + where);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      for (std::size_t i = 0; i < kJointCount; ++i) (samples[k].*member)[i] = values[k * kJointCount + i];
    }
  };
  read("theta", &control::ArmResponse::theta);
  read("omega", &control::ArmResponse::omega);
  read("tau", &control::ArmResponse::tau);
  return samples;
}

vision::Image read_image(hid_t images, const char* name) {
  if (H5Lexists(images, name, H5P_DEFAULT) <= 0) return {};
  Handle d(H5Dopen2(images, name, H5P_DEFAULT), H5Dclose);
  const auto dims = dimensions(d);
  if (dims.size() != 3 || dims[2] != 3) throw Failure(std::string("/images/") + name + " is not [height, width, 3]");
  vision::Image image{static_cast<int>(dims[1]), static_cast<int>(dims[0]),
                      std::vector<std::uint8_t>(dims[0] * dims[1] * 3)};
  check(H5Dread(d, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, image.rgb.data()),
        std::string("reading /images/") + name);
  return image;
}

// HDF5 prints its own error stack to stderr unless told not to; the errors here say more.
void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace

void write_episode(const Episode& e, const std::filesystem::path& path) {
  quiet_hdf5();
  if (e.leader.size() != e.follower.size()) {
    throw std::runtime_error("episode " + e.id + ": leader and follower traces differ in length");
  }
  std::filesystem::path temporary = path;
  temporary += ".partial";
  try {
    {
      Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
      if (!file.valid()) throw Failure("cannot create the file (is its folder there and writable?)");
      const Handle root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
      attribute(root, "format", std::string("turner-episode"));
      attribute(root, "format_version", kEpisodeFormatVersion);
      attribute(root, "id", e.id);
      attribute(root, "source", std::string(source_name(e.source)));
      attribute(root, "object", e.object);
      attribute(root, "mass_kg", e.mass_kg);
      attribute(root, "seed", e.seed);
      attribute(root, "rate_hz", e.rate_hz);
      attribute(root, "command_x_m", e.command.x_m);
      attribute(root, "command_y_m", e.command.y_m);
      attribute(root, "command_T_s", e.command.completion_time_s);
      attribute(root, "success", e.success ? 1 : 0);
      attribute(root, "completion_time_s", e.measured_completion_time_s);
      write_arm(file, "leader", e.leader);
      write_arm(file, "follower", e.follower);
      const Handle images = group(file, "images");
      if (!e.start_image.empty()) write_image(images, "start", e.start_image);
      if (!e.end_image.empty()) write_image(images, "end", e.end_image);
      if (e.truth) {
        const Handle truth = group(file, "truth");
        attribute(truth, "x_m", e.truth->x_m);
        attribute(truth, "y_m", e.truth->y_m);
        attribute(truth, "object_tray_contact_s", e.truth->object_tray_contact_s);
        attribute(truth, "object_on_tray", e.truth->object_on_tray ? 1 : 0);
        attribute(truth, "turner_tray_contact_s", e.truth->turner_tray_contact_s);
      }
    }
    std::filesystem::rename(temporary, path);
  } catch (const std::exception& error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot write episode " + path.string() + ": " + error.what());
  }
}

Episode read_episode(const std::filesystem::path& path) {
  quiet_hdf5();
  if (!std::filesystem::exists(path)) throw std::runtime_error("no episode file at " + path.string());
  try {
    Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.valid()) throw Failure("not an HDF5 file (truncated or corrupt?)");
    const Handle root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
    if (read_string(root, "format") != "turner-episode") throw Failure("not a turner episode (format attribute)");
    const int version = read_int(root, "format_version");
    if (version != kEpisodeFormatVersion) {
      throw Failure("format_version " + std::to_string(version) + ", this turner reads version " +
                    std::to_string(kEpisodeFormatVersion));
    }
    Episode e;
    e.id = read_string(root, "id");
    const std::string source = read_string(root, "source");
    if (source != "demonstration" && source != "autonomous") throw Failure("unknown source '" + source + "'");
    e.source = source == "demonstration" ? EpisodeSource::demonstration : EpisodeSource::autonomous;
    e.object = read_string(root, "object");
    e.mass_kg = read_double(root, "mass_kg");
    e.seed = read_u64(root, "seed");
    e.rate_hz = read_double(root, "rate_hz");
    e.command = {read_double(root, "command_x_m"), read_double(root, "command_y_m"), read_double(root, "command_T_s")};
    e.success = read_int(root, "success") != 0;
    e.measured_completion_time_s = read_double(root, "completion_time_s");
    e.leader = read_arm(file, "leader");
    e.follower = read_arm(file, "follower");
    if (e.leader.size() != e.follower.size()) throw Failure("leader and follower traces differ in length");
    if (H5Lexists(file, "images", H5P_DEFAULT) > 0) {
      Handle images(H5Gopen2(file, "images", H5P_DEFAULT), H5Gclose);
      e.start_image = read_image(images, "start");
      e.end_image = read_image(images, "end");
    }
    if (H5Lexists(file, "truth", H5P_DEFAULT) > 0) {
      Handle truth(H5Gopen2(file, "truth", H5P_DEFAULT), H5Gclose);
      e.truth = Episode::Truth{read_double(truth, "x_m"), read_double(truth, "y_m"),
                               read_double(truth, "object_tray_contact_s"), read_int(truth, "object_on_tray") != 0};
      // Files written before the turner's contact was recorded lack it: they read as "none".
      if (H5Aexists(truth, "turner_tray_contact_s") > 0) {
        e.truth->turner_tray_contact_s = read_double(truth, "turner_tray_contact_s");
      }
    }
    return e;
  } catch (const Failure& error) {
    throw std::runtime_error("episode " + path.string() + ": " + error.what());
  }
}

}  // namespace turner::dataset
