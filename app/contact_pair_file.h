// Files of contact pairs in input coordinates: CSV with the header px,py,pz,qx,qy,qz (further
// columns allowed and kept), or JSON {"pairs": [{"p": [x, y, z], "q": [x, y, z]}, ...]}.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dk {

/// One contact pair, input frame and units.
struct ContactPoints {
  Eigen::Vector3d p_input = Eigen::Vector3d::Zero();  ///< first contact
  Eigen::Vector3d q_input = Eigen::Vector3d::Zero();  ///< second contact
};

/// The pairs of one file.
struct ContactPairFile {
  std::vector<ContactPoints> pairs;        ///< in file order
  std::vector<std::string> extra_columns;  ///< CSV columns after the six coordinates
  std::vector<std::vector<double>> extra;  ///< their values, one row per pair
};

/// Reads `path`: JSON if it ends in .json, else CSV. Throws InputError naming the file and,
/// for CSV, the line, for an unreadable file, a wrong header, a short or non-numeric row, a
/// non-finite value, a pair whose two points coincide, or a file without pairs.
ContactPairFile readContactPairs(const std::string& path);

/// The CSV text of `file` (header, then one row per pair, %.17g so that it reads back exactly).
std::string contactPairsCsv(const ContactPairFile& file);

}  // namespace dk
