#include "odyn/io/Hdf5Writer.h"

#include <hdf5.h>

#include <chrono>

#include "odyn/core/Error.h"
#include "odyn/version.h"

namespace odyn {

namespace {

constexpr hsize_t kChunkRows = 512;
// A flush of a partial chunk rewrites that chunk compressed, and in SWMR mode the file space
// of the older copy is not reused: flushing every 0.25 s made a 20 s car run's file 47 MB
// (8x its CSV) and the run 1.4x slower. Full chunks go out as they fill; partial ones at
// most every kPartialFlushSeconds.
constexpr double kPartialFlushSeconds = 2.0;

// A scalar UTF-8 string attribute on an object.
bool stringAttribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, value.empty() ? "" : value.c_str()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

}  // namespace

struct Hdf5Writer::Impl {
  std::string path;
  hid_t file = -1;
  std::vector<hid_t> sets;
  std::vector<std::vector<double>> pending;  // per channel, the rows not yet appended
  std::size_t rows = 0, written = 0;
  std::chrono::steady_clock::time_point lastFlush = std::chrono::steady_clock::now();

  [[noreturn]] void fail(const std::string& what) const { throw OutputError("HDF5 file '" + path + "': " + what); }
  void create(const std::vector<Channel>& channels, const std::string& modelName);
  ~Impl() {
    for (hid_t d : sets) H5Dclose(d);
    if (file >= 0) H5Fclose(file);
  }
};

void Hdf5Writer::Impl::create(const std::vector<Channel>& channels, const std::string& modelName) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report, not HDF5's stack dump
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);  // needed for SWMR
  file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) fail("cannot create it");
  if (!stringAttribute(file, "odyn_version", ODYN_VERSION) || !stringAttribute(file, "model", modelName))
    fail("cannot write its attributes");
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &kChunkRows);
  H5Pset_shuffle(dcpl);
  H5Pset_deflate(dcpl, 4);
  for (const Channel& c : channels) {
    const hid_t space = H5Screate_simple(1, &zero, &unlimited);
    const hid_t d = H5Dcreate2(file, datasetName(c.name).c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Sclose(space);
    if (d < 0) {
      H5Pclose(dcpl);
      fail("cannot create the dataset of channel '" + c.name + "' (a duplicate name?)");
    }
    sets.push_back(d);
    if (!stringAttribute(d, "unit", c.unit) || !stringAttribute(d, "name", c.name)) fail("cannot write the attributes of '" + c.name + "'");
  }
  H5Pclose(dcpl);
  pending.assign(channels.size(), {});
  // From here readers may open the file while it grows, and a kill leaves it readable.
  if (H5Fstart_swmr_write(file) < 0) fail("cannot start single-writer/multiple-reader mode");
}

Hdf5Writer::Hdf5Writer(const std::string& path, const std::vector<Channel>& channels, const std::string& modelName)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->create(channels, modelName);
}

Hdf5Writer::~Hdf5Writer() {
  try {
    flush();
  } catch (const OutputError&) {
    // Reported by the write that failed; the file keeps what was appended before.
  }
}

std::string Hdf5Writer::datasetName(const std::string& channel) {
  std::string out;
  for (char c : channel) out += c == '/' ? "%2F" : c == '%' ? "%25" : std::string(1, c);
  return out == "." ? "%2E" : out;
}

std::size_t Hdf5Writer::rows() const { return impl_->rows; }

void Hdf5Writer::write(const std::vector<double>& values) {
  if (values.size() != impl_->sets.size())
    throw Error("HDF5 row for '" + impl_->path + "' has " + std::to_string(values.size()) + " values, expected " +
                std::to_string(impl_->sets.size()));
  for (std::size_t k = 0; k < values.size(); ++k) impl_->pending[k].push_back(values[k]);
  ++impl_->rows;
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->lastFlush).count();
  if (impl_->rows % kChunkRows == 0 || waited >= kPartialFlushSeconds) flush();  // a chunk filled, or time
}

void Hdf5Writer::flush() {
  Impl& m = *impl_;
  m.lastFlush = std::chrono::steady_clock::now();
  const hsize_t n = m.rows - m.written;
  if (n == 0) return;
  const hsize_t start = m.written, total = m.rows;
  for (std::size_t k = 0; k < m.sets.size(); ++k) {
    if (H5Dset_extent(m.sets[k], &total) < 0) m.fail("cannot extend a dataset");
    const hid_t fileSpace = H5Dget_space(m.sets[k]);
    H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, &start, nullptr, &n, nullptr);
    const hid_t memSpace = H5Screate_simple(1, &n, nullptr);
    const herr_t rc = H5Dwrite(m.sets[k], H5T_NATIVE_DOUBLE, memSpace, fileSpace, H5P_DEFAULT, m.pending[k].data());
    H5Sclose(memSpace);
    H5Sclose(fileSpace);
    if (rc < 0) m.fail("write failed (disk full or not writable)");
    m.pending[k].clear();
  }
  m.written = m.rows;
  if (H5Fflush(m.file, H5F_SCOPE_LOCAL) < 0) m.fail("flush failed");
}

}  // namespace odyn
