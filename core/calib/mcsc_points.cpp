#include "core/calib/mcsc_points.h"

#include <cmath>
#include <filesystem>

#include "core/camera/mcsc_rad.h"
#include "core/util/text.h"

namespace chiro::calib {
namespace {

using util::Error;
using util::Expected;

struct NumberRow {
  int line = 0;  // 1-based, in the file
  std::vector<double> values;
};

// The rows of a numeric matrix file: every line that is neither blank nor an Octave comment.
Expected<std::vector<NumberRow>> ReadNumberRows(const std::string& path) {
  auto text = util::ReadTextFile(path);
  if (!text) return text.error();
  std::vector<NumberRow> rows;
  const auto lines = util::SplitLines(*text);
  for (size_t l = 0; l < lines.size(); ++l) {
    if (camera::IsOctaveComment(lines[l])) continue;
    const auto fields = util::SplitBlanks(lines[l]);
    if (fields.empty()) continue;
    NumberRow row{static_cast<int>(l + 1), {}};
    row.values.reserve(fields.size());
    for (size_t c = 0; c < fields.size(); ++c) {
      const auto value = util::ParseDouble(fields[c], /*allow_nan=*/true);
      if (!value) {
        return Error::At(path, row.line,
                         "column " + std::to_string(c + 1) + ": expected a number or nan, found '" + fields[c] + "'");
      }
      row.values.push_back(*value);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// IdMat.dat: M rows of N zeros and ones.
Expected<std::vector<NumberRow>> ReadIdMat(const std::string& path) {
  auto rows = ReadNumberRows(path);
  if (!rows) return rows.error();
  if (rows->empty()) return Error{path + ": expected one row of 0/1 per camera, found no rows"};
  const size_t frames = rows->front().values.size();
  for (const NumberRow& row : *rows) {
    if (row.values.size() != frames) {
      return Error::At(path, row.line,
                       "expected " + std::to_string(frames) + " columns (as the first row), found " +
                           std::to_string(row.values.size()));
    }
    for (size_t c = 0; c < frames; ++c) {
      if (row.values[c] != 0 && row.values[c] != 1) {
        return Error::At(
            path, row.line,
            "column " + std::to_string(c + 1) + ": expected 0 or 1, found " + util::FormatDouble(row.values[c]));
      }
    }
  }
  return rows;
}

Expected<std::vector<camera::ImageSize>> ReadResolutions(const std::string& path, size_t cameras) {
  auto rows = ReadNumberRows(path);
  if (!rows) return rows.error();
  if (rows->size() != cameras) {
    return Error{path + ": expected " + std::to_string(cameras) + " lines 'width height' (one per camera of IdMat), " +
                 "found " + std::to_string(rows->size())};
  }
  std::vector<camera::ImageSize> sizes;
  for (const NumberRow& row : *rows) {
    const auto& v = row.values;
    const bool whole = v.size() == 2 && v[0] >= 1 && v[1] >= 1 && v[0] == std::floor(v[0]) && v[1] == std::floor(v[1]);
    if (!whole) return Error::At(path, row.line, "expected 'width height', two positive whole numbers");
    sizes.push_back({static_cast<int>(v[0]), static_cast<int>(v[1])});
  }
  return sizes;
}

// Fills points from points.dat's rows (3 per camera) where IdMat says seen.
util::Status FillSeenPoints(const std::vector<NumberRow>& rows, const std::vector<NumberRow>& idmat,
                            const std::string& path, LightPoints& points) {
  const size_t frames = idmat.front().values.size();
  if (rows.size() != 3 * idmat.size()) {
    return Error{path + ": expected " + std::to_string(3 * idmat.size()) + " rows (x, y, 1 for each of IdMat's " +
                 std::to_string(idmat.size()) + " cameras), found " + std::to_string(rows.size())};
  }
  for (const NumberRow& row : rows) {
    if (row.values.size() != frames) {
      return Error::At(
          path, row.line,
          "expected " + std::to_string(frames) + " columns (as IdMat), found " + std::to_string(row.values.size()));
    }
  }
  for (size_t c = 0; c < idmat.size(); ++c) {
    const NumberRow& x = rows[3 * c];
    const NumberRow& y = rows[3 * c + 1];
    const NumberRow& w = rows[3 * c + 2];
    for (size_t f = 0; f < frames; ++f) {
      if (idmat[c].values[f] == 0) continue;
      const bool finite = std::isfinite(x.values[f]) && std::isfinite(y.values[f]) && std::isfinite(w.values[f]);
      if (!finite || w.values[f] == 0) {
        return Error::At(path, finite ? w.line : x.line,
                         "column " + std::to_string(f + 1) + ": IdMat marks camera " + std::to_string(c + 1) +
                             " as seeing the point, expected finite x, y and a non-zero third row");
      }
      points.u(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(f)) = x.values[f] / w.values[f];
      points.v(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(f)) = y.values[f] / w.values[f];
    }
  }
  return util::Ok{};
}

std::string FormatRow(const Eigen::RowVectorXd& row) {
  std::string line;
  for (Eigen::Index f = 0; f < row.size(); ++f) {
    if (f > 0) line += ' ';
    line += std::isnan(row(f)) ? "nan" : util::FormatDouble(row(f));
  }
  return line + "\n";
}

}  // namespace

util::Expected<McscPoints> ReadMcscPoints(const std::string& points_path, const std::string& idmat_path,
                                          const std::string& res_path, const std::vector<std::string>& rad_paths) {
  auto idmat = ReadIdMat(idmat_path);
  if (!idmat) return idmat.error();
  const size_t cameras = idmat->size();
  auto rows = ReadNumberRows(points_path);
  if (!rows) return rows.error();
  auto sizes = ReadResolutions(res_path, cameras);
  if (!sizes) return sizes.error();
  if (!rad_paths.empty() && rad_paths.size() != cameras) {
    return Error{"expected one .rad file per camera of " + idmat_path + " (" + std::to_string(cameras) + "), given " +
                 std::to_string(rad_paths.size())};
  }
  McscPoints result;
  result.points = LightPoints::Empty(static_cast<int>(cameras), static_cast<int>(idmat->front().values.size()));
  for (size_t c = 0; c < cameras; ++c) result.points.cameras[c] = "camera" + std::to_string(c + 1);
  result.points.sizes = *sizes;
  if (auto filled = FillSeenPoints(*rows, *idmat, points_path, result.points); !filled) return filled.error();
  result.lenses.assign(cameras, std::nullopt);
  for (size_t c = 0; c < rad_paths.size(); ++c) {
    auto lens = camera::ReadMcscRad(rad_paths[c]);
    if (!lens) return lens.error();
    result.lenses[c] = *lens;
  }
  return result;
}

util::Status WriteMcscPoints(const McscPoints& points, const std::string& folder) {
  const LightPoints& p = points.points;
  const std::filesystem::path dir(folder);
  if (!points.lenses.empty() && points.lenses.size() != static_cast<size_t>(p.camera_count())) {
    return Error{folder + ": expected one lens entry per camera (" + std::to_string(p.camera_count()) + "), given " +
                 std::to_string(points.lenses.size())};
  }
  std::string xy1, idmat, res;
  for (int c = 0; c < p.camera_count(); ++c) {
    const camera::ImageSize& size = p.sizes[static_cast<size_t>(c)];
    if (!size.Known()) return Error{(dir / "Res.dat").string() + ": camera " + p.cameras[c] + " has no image size"};
    res += std::to_string(size.width) + " " + std::to_string(size.height) + "\n";
    // A point half seen (x without y) is not seen: nan in all three rows, as the toolbox writes it.
    const double nan = std::nan("");
    Eigen::RowVectorXd x(p.frame_count()), y(p.frame_count()), ones(p.frame_count()), seen(p.frame_count());
    for (int f = 0; f < p.frame_count(); ++f) {
      const bool in_view = p.Seen(c, f);
      x(f) = in_view ? p.u(c, f) : nan;
      y(f) = in_view ? p.v(c, f) : nan;
      ones(f) = in_view ? 1 : nan;
      seen(f) = in_view ? 1 : 0;
    }
    xy1 += FormatRow(x) + FormatRow(y) + FormatRow(ones);
    idmat += FormatRow(seen);
  }
  for (const auto& [name, text] : {std::pair{"points.dat", &xy1}, {"IdMat.dat", &idmat}, {"Res.dat", &res}}) {
    if (auto written = util::WriteTextFile((dir / name).string(), *text); !written) return written;
  }
  for (size_t c = 0; c < points.lenses.size(); ++c) {
    if (!points.lenses[c]) continue;
    const std::string path = (dir / ("camera" + std::to_string(c + 1) + ".rad")).string();
    auto text = camera::FormatMcscRad(*points.lenses[c], path);
    if (!text) return text.error();
    if (auto written = util::WriteTextFile(path, *text); !written) return written;
  }
  return util::Ok{};
}

}  // namespace chiro::calib
