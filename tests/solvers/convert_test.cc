// core/sparse/convert: triplets and dense row-major scatters of CSC slot values.

#include <gtest/gtest.h>

#include <vector>

#include "sotp/core/errors.h"
#include "sotp/core/sparse/convert.h"

namespace sotp::sparse {
namespace {

// 3 x 3 pattern with entries (0,0) (2,0) (1,1) (0,2) (2,2), values 1..5 in slot order.
SparsityPattern Pattern() {
  return SparsityPattern::Build(3, 3, {2, 0, 1, 0, 2}, {0, 0, 1, 2, 2}, nullptr);
}
const std::vector<double> kValues = {1, 2, 3, 4, 5};

TEST(Convert, TripletsFollowSlotOrder) {
  const SparsityPattern p = Pattern();
  std::vector<int> rows(p.nnz()), cols(p.nnz());
  SlotTriplets(p, rows.data(), cols.data());
  EXPECT_EQ(rows, (std::vector<int>{0, 2, 1, 0, 2}));
  EXPECT_EQ(cols, (std::vector<int>{0, 0, 1, 2, 2}));
  SlotTriplets(p, rows.data(), cols.data(), 1);
  EXPECT_EQ(rows, (std::vector<int>{1, 3, 2, 1, 3}));
}

TEST(Convert, ToDenseAndSymmetricLower) {
  const SparsityPattern p = Pattern();
  Eigen::MatrixXd expected(3, 3);
  expected << 1, 0, 4, 0, 3, 0, 2, 0, 5;
  EXPECT_EQ(ToDense(p, kValues.data()), expected);
  const SparsityPattern lower = SparsityPattern::Build(2, 2, {0, 1, 1}, {0, 0, 1}, nullptr, true);
  const std::vector<double> v = {1, 2, 3};
  Eigen::Matrix2d sym;
  sym << 1, 2, 2, 3;
  EXPECT_EQ(ToDense(lower, v.data(), true), Eigen::MatrixXd(sym));
}

TEST(Convert, FullScatterIsTheRowMajorMatrix) {
  const SparsityPattern p = Pattern();
  const DenseRowMajorScatter s = DenseRowMajorScatter::Full(p);
  std::vector<double> dense(9, -7.0);  // Apply must overwrite, not accumulate into garbage
  s.Apply(kValues.data(), dense.data());
  EXPECT_EQ(dense, (std::vector<double>{1, 0, 4, 0, 3, 0, 2, 0, 5}));
}

TEST(Convert, SelectedSignedRowsAndDroppedColumns) {
  const SparsityPattern p = Pattern();
  // Row 2 twice (+ and -), row 0 once; column 1 dropped, column 2 -> dense column 0.
  const std::vector<RowTarget> targets = {{2, 0, 1.0}, {2, 1, -1.0}, {0, 2, 1.0}};
  const DenseRowMajorScatter s(p, targets, {1, -1, 0}, 3, 2);
  std::vector<double> dense(6);
  s.Apply(kValues.data(), dense.data());
  EXPECT_EQ(dense, (std::vector<double>{5, 2, -5, -2, 4, 1}));
}

TEST(Convert, RejectsOutOfRangeMaps) {
  const SparsityPattern p = Pattern();
  EXPECT_THROW(DenseRowMajorScatter(p, {{3, 0, 1.0}}, {}, 1, 3), InputError);
  EXPECT_THROW(DenseRowMajorScatter(p, {{0, 1, 1.0}}, {}, 1, 3), InputError);
  EXPECT_THROW(DenseRowMajorScatter(p, {}, {0, 1}, 1, 2), InputError);
  EXPECT_THROW(DenseRowMajorScatter(p, {}, {}, 1, 2), InputError);
}

}  // namespace
}  // namespace sotp::sparse
