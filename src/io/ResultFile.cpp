#include "odyn/io/ResultFile.h"

#include <stdexcept>

#include "odyn/io/CsvWriter.h"
#include "odyn/io/Hdf5Writer.h"

namespace odyn {

ResultFormat parseResultFormat(const std::string& text) {
  if (text == "csv") return ResultFormat::Csv;
  if (text == "hdf5" || text == "h5") return ResultFormat::Hdf5;
  throw std::invalid_argument("the result format must be csv or hdf5, got '" + text + "'");
}

std::string resultExtension(ResultFormat format) { return format == ResultFormat::Csv ? ".csv" : ".h5"; }

std::unique_ptr<ResultFile> openResultFile(const std::string& path, const std::vector<Channel>& channels,
                                           ResultFormat format, const std::string& modelName) {
  if (format == ResultFormat::Hdf5) return std::make_unique<Hdf5Writer>(path, channels, modelName);
  return std::make_unique<CsvWriter>(path, channels);
}

}  // namespace odyn
