#include "sotp/core/sparse/pattern.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "sotp/core/errors.h"

namespace sotp::sparse {

SparsityPattern SparsityPattern::Build(int num_rows, int num_cols, const std::vector<int>& rows,
                                       const std::vector<int>& cols,
                                       std::vector<int>* slot_of_entry, bool lower_triangle) {
  if (rows.size() != cols.size()) {
    throw InputError("SparsityPattern: rows and cols differ in length");
  }
  const int n = static_cast<int>(rows.size());
  std::vector<int> r(rows), c(cols);
  for (int k = 0; k < n; ++k) {
    if (r[k] < 0 || r[k] >= num_rows || c[k] < 0 || c[k] >= num_cols) {
      throw InputError("SparsityPattern: entry (" + std::to_string(r[k]) + ", " +
                       std::to_string(c[k]) + ") outside a " + std::to_string(num_rows) + "x" +
                       std::to_string(num_cols) + " matrix");
    }
    if (lower_triangle && r[k] < c[k]) std::swap(r[k], c[k]);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return c[a] != c[b] ? c[a] < c[b] : r[a] < r[b]; });

  SparsityPattern p;
  p.num_rows_ = num_rows;
  p.num_cols_ = num_cols;
  p.col_ptr_.assign(num_cols + 1, 0);
  if (slot_of_entry) slot_of_entry->assign(n, -1);
  for (int i = 0; i < n; ++i) {
    const int k = order[i];
    const bool fresh =
        p.row_index_.empty() || p.col_index_.back() != c[k] || p.row_index_.back() != r[k];
    if (fresh) {
      p.row_index_.push_back(r[k]);
      p.col_index_.push_back(c[k]);
      ++p.col_ptr_[c[k] + 1];
    }
    if (slot_of_entry) (*slot_of_entry)[k] = static_cast<int>(p.row_index_.size()) - 1;
  }
  std::partial_sum(p.col_ptr_.begin(), p.col_ptr_.end(), p.col_ptr_.begin());
  return p;
}

int SparsityPattern::Find(int row, int col) const {
  if (col < 0 || col >= num_cols_) return -1;
  const auto begin = row_index_.begin() + col_ptr_[col];
  const auto end = row_index_.begin() + col_ptr_[col + 1];
  const auto it = std::lower_bound(begin, end, row);
  return (it != end && *it == row) ? static_cast<int>(it - row_index_.begin()) : -1;
}

}  // namespace sotp::sparse
