#include "math/types.hpp"

namespace orbit::math {

Mat3 mat3FromRows(const std::array<std::array<double, 3>, 3>& rows) {
  Mat3 m(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) at(m, r, c) = rows[r][c];
  return m;
}

std::array<std::array<double, 3>, 3> rowsOf(const Mat3& m) {
  std::array<std::array<double, 3>, 3> rows{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[r][c] = at(m, r, c);
  return rows;
}

}  // namespace orbit::math
