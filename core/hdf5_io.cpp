#include "core/hdf5_io.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace drillsim::h5 {
namespace fs = std::filesystem;

namespace {
std::vector<hsize_t> dims_of(std::size_t n, const std::vector<std::size_t>& shape) {
  if (shape.empty()) return {static_cast<hsize_t>(n)};
  std::vector<hsize_t> d(shape.begin(), shape.end());
  return d;
}
std::size_t count_of(const std::vector<std::size_t>& shape) {
  std::size_t n = 1;
  for (auto s : shape) n *= s;
  return n;
}
}  // namespace

Writer::Writer(fs::path final_path) : final_path_(std::move(final_path)) {
  H5::Exception::dontPrint();
  if (!final_path_.parent_path().empty()) fs::create_directories(final_path_.parent_path());
  tmp_path_ = temporary_name_for(final_path_);
  file_ = std::make_unique<H5::H5File>(tmp_path_.string(), H5F_ACC_TRUNC);
}

Writer::~Writer() {
  if (!committed_) {
    try {
      file_.reset();
    } catch (...) {
    }
    std::error_code ec;
    fs::remove(tmp_path_, ec);
  }
}

namespace {
/// The group below `parent` that holds the path's leaf, from `start` on (made where missing). Recursive, so
/// no H5::Group is ever assigned (its implicit copy assignment is deprecated).
H5::Group descend(const H5::Group& parent, const std::string& path, std::size_t start, std::string* leaf) {
  const std::size_t slash = path.find('/', start);
  if (slash == std::string::npos) {
    *leaf = path.substr(start);
    return parent;
  }
  const std::string name = path.substr(start, slash - start);
  const H5::Group next = parent.nameExists(name) ? parent.openGroup(name) : parent.createGroup(name);
  return descend(next, path, slash + 1, leaf);
}
}  // namespace

H5::Group Writer::group_for(const std::string& path, std::string* leaf) {
  return descend(file_->openGroup("/"), path, path[0] == '/' ? 1 : 0, leaf);
}

void Writer::write(const std::string& path, const std::vector<double>& data, const std::vector<std::size_t>& shape) {
  if (!shape.empty() && count_of(shape) != data.size()) {
    throw std::logic_error(fmt::format("h5 write {}: shape does not match data size", path));
  }
  std::string leaf;
  H5::Group g = group_for(path, &leaf);
  const auto dims = dims_of(data.size(), shape);
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DataSet ds = g.createDataSet(leaf, H5::PredType::NATIVE_DOUBLE, space);
  if (!data.empty()) ds.write(data.data(), H5::PredType::NATIVE_DOUBLE);
}

void Writer::write_int(const std::string& path, const std::vector<std::int64_t>& data,
                       const std::vector<std::size_t>& shape) {
  std::string leaf;
  H5::Group g = group_for(path, &leaf);
  const auto dims = dims_of(data.size(), shape);
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DataSet ds = g.createDataSet(leaf, H5::PredType::NATIVE_INT64, space);
  if (!data.empty()) ds.write(data.data(), H5::PredType::NATIVE_INT64);
}

void Writer::write_strings(const std::string& path, const std::vector<std::string>& data) {
  std::string leaf;
  H5::Group g = group_for(path, &leaf);
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  const hsize_t n = data.size();
  H5::DataSpace space(1, &n);
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  H5::DataSet ds = g.createDataSet(leaf, type, space);
  if (!data.empty()) ds.write(ptrs.data(), type);
}

namespace {
template <typename F>
void with_object(H5::H5File& f, const std::string& object, F&& fn) {
  if (object == "/" || object.empty()) {
    H5::Group g = f.openGroup("/");
    fn(static_cast<H5::H5Object&>(g));
    return;
  }
  const H5O_type_t t = f.childObjType(object);
  if (t == H5O_TYPE_GROUP) {
    H5::Group g = f.openGroup(object);
    fn(static_cast<H5::H5Object&>(g));
  } else {
    H5::DataSet d = f.openDataSet(object);
    fn(static_cast<H5::H5Object&>(d));
  }
}
}  // namespace

void Writer::attribute(const std::string& object, const std::string& name, const std::string& value) {
  with_object(*file_, object, [&](H5::H5Object& o) {
    H5::StrType type(H5::PredType::C_S1, value.size() + 1);
    H5::Attribute a = o.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
    a.write(type, value.c_str());
  });
}

void Writer::attribute(const std::string& object, const std::string& name, double value) {
  with_object(*file_, object, [&](H5::H5Object& o) {
    H5::Attribute a = o.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
    a.write(H5::PredType::NATIVE_DOUBLE, &value);
  });
}

void Writer::attribute(const std::string& object, const std::string& name, std::int64_t value) {
  with_object(*file_, object, [&](H5::H5Object& o) {
    H5::Attribute a = o.createAttribute(name, H5::PredType::NATIVE_INT64, H5::DataSpace(H5S_SCALAR));
    a.write(H5::PredType::NATIVE_INT64, &value);
  });
}

void Writer::stamp_provenance() {
  attribute("/", "drillsim_version", version());
  attribute("/", "git_revision", git_revision());
  attribute("/", "created_at", utc_timestamp());
}

void Writer::commit() {
  file_->flush(H5F_SCOPE_GLOBAL);
  file_->close();
  file_.reset();
  std::error_code ec;
  fs::rename(tmp_path_, final_path_, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", tmp_path_.string(), final_path_.string(), ec.message()));
  committed_ = true;
}

Reader::Reader(const fs::path& path) : path_(path) {
  H5::Exception::dontPrint();
  if (!fs::exists(path)) throw InputError(fmt::format("{}: no such file", path.string()));
  try {
    file_ = std::make_unique<H5::H5File>(path.string(), H5F_ACC_RDONLY);
  } catch (const H5::Exception&) {
    throw InputError(fmt::format("{}: not a readable HDF5 file", path.string()));
  }
}

bool Reader::exists(const std::string& path) const {
  // Check each component so that a missing parent group does not raise.
  std::size_t start = path[0] == '/' ? 1 : 0;
  std::string sofar;
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    sofar += '/';
    sofar += path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!H5Lexists(file_->getId(), sofar.c_str(), H5P_DEFAULT)) return false;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

namespace {
template <class T> const H5::PredType& native_type();
template <> const H5::PredType& native_type<double>() { return H5::PredType::NATIVE_DOUBLE; }
template <> const H5::PredType& native_type<std::int64_t>() { return H5::PredType::NATIVE_INT64; }
}  // namespace

template <class T>
std::vector<T> Reader::read(const std::string& path, std::vector<std::size_t>* shape) const {
  if (!exists(path)) throw InputError(fmt::format("{}: no dataset '{}'", path_.string(), path));
  H5::DataSet ds = file_->openDataSet(path);
  H5::DataSpace sp = ds.getSpace();
  const int rank = sp.getSimpleExtentNdims();
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) sp.getSimpleExtentDims(dims.data());
  std::size_t n = 1;
  for (auto d : dims) n *= d;
  std::vector<T> out(n);
  if (n > 0) ds.read(out.data(), native_type<T>());
  if (shape) shape->assign(dims.begin(), dims.end());
  return out;
}

template std::vector<double> Reader::read<double>(const std::string&, std::vector<std::size_t>*) const;
template std::vector<std::int64_t> Reader::read<std::int64_t>(const std::string&, std::vector<std::size_t>*) const;

std::vector<std::string> Reader::read_strings(const std::string& path) const {
  if (!exists(path)) throw InputError(fmt::format("{}: no dataset '{}'", path_.string(), path));
  H5::DataSet ds = file_->openDataSet(path);
  H5::DataSpace sp = ds.getSpace();
  hsize_t n = 0;
  sp.getSimpleExtentDims(&n);
  std::vector<char*> ptrs(n, nullptr);
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  if (n > 0) ds.read(ptrs.data(), type);
  std::vector<std::string> out;
  for (auto* p : ptrs) out.emplace_back(p ? p : "");
  if (n > 0) H5Dvlen_reclaim(type.getId(), sp.getId(), H5P_DEFAULT, ptrs.data());
  return out;
}

bool Reader::has_attribute(const std::string& object, const std::string& name) const {
  if (object != "/" && !exists(object)) return false;
  return H5Aexists_by_name(file_->getId(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string Reader::attribute_string(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) throw InputError(fmt::format("{}: no attribute '{}' on '{}'", path_.string(), name, object));
  std::string out;
  with_object(*file_, object, [&](H5::H5Object& o) {
    H5::Attribute a = o.openAttribute(name);
    H5::StrType type = a.getStrType();
    a.read(type, out);
  });
  return out;
}

double Reader::attribute_double(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) throw InputError(fmt::format("{}: no attribute '{}' on '{}'", path_.string(), name, object));
  double v = 0.0;
  with_object(*file_, object, [&](H5::H5Object& o) {
    H5::Attribute a = o.openAttribute(name);
    a.read(H5::PredType::NATIVE_DOUBLE, &v);
  });
  return v;
}

std::vector<std::string> Reader::list(const std::string& group) const {
  std::vector<std::string> out;
  if (group != "/" && !exists(group)) return out;
  H5::Group g = file_->openGroup(group);
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.push_back(g.getObjnameByIdx(i));
  return out;
}

}  // namespace drillsim::h5
