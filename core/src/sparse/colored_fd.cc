#include "sotp/core/sparse/colored_fd.h"

#include <ColPack/ColPackHeaders.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "fd_stencil.h"
#include "sotp/core/errors.h"

namespace sotp::sparse {
namespace {

/// Greedy partial distance-2 column colouring by ColPack, from the pattern in ADOL-C's
/// row-compressed form (row i: count, then column indices). Returns colours 0..k-1.
std::vector<int> ColorColumns(const SparsityPattern& p, ColoringOrdering ordering) {
  const int m = p.num_rows(), n = p.num_cols();
  std::vector<int> colors(n, 0);
  if (p.nnz() == 0 || m == 0 || n == 0) return colors;
  // CSC -> row lists.
  std::vector<unsigned int> count(m, 0);
  for (int r : p.row_index()) ++count[r];
  std::vector<unsigned int> storage(static_cast<size_t>(p.nnz()) + m);
  std::vector<unsigned int*> rows(m);
  std::vector<unsigned int> fill(m, 1);
  size_t offset = 0;
  for (int r = 0; r < m; ++r) {
    rows[r] = storage.data() + offset;
    rows[r][0] = count[r];
    offset += count[r] + 1;
  }
  for (int j = 0; j < n; ++j) {
    for (int s = p.col_ptr()[j]; s < p.col_ptr()[j + 1]; ++s) {
      const int r = p.row_index()[s];
      rows[r][fill[r]++] = static_cast<unsigned int>(j);
    }
  }
  ColPack::BipartiteGraphPartialColoringInterface graph(SRC_MEM_ADOLC, rows.data(), m, n);
  // Not graph.PartialDistanceTwoColoring(): in ColPack 1.0.10 built with OpenMP it dispatches to
  // a speculative parallel colouring whose result (and colour count) changes from run to run.
  // The ordering followed by the serial greedy colouring is deterministic.
  graph.OrderVertices(ToString(ordering), "COLUMN_PARTIAL_DISTANCE_TWO");
  graph.PartialDistanceTwoColumnColoring_serial();
  std::vector<int> raw;
  graph.GetRightVertexColors(raw);
  if (static_cast<int>(raw.size()) != n) {
    throw NumericalError("ColoredFiniteDifference: ColPack returned " + std::to_string(raw.size()) +
                         " colours for " + std::to_string(n) + " columns");
  }
  // Renumber to 0..k-1 in order of first appearance (ColPack may skip values).
  int max_color = 0;
  for (int c : raw) max_color = std::max(max_color, c);
  std::vector<int> renumber(max_color + 1, -1);
  int k = 0;
  for (int j = 0; j < n; ++j) {
    if (raw[j] < 0)
      throw NumericalError("ColoredFiniteDifference: ColPack left a column uncoloured");
    if (renumber[raw[j]] < 0) renumber[raw[j]] = k++;
    colors[j] = renumber[raw[j]];
  }
  return colors;
}

/// Always-on invariant: no row has two entries of one colour (else CPR recovery is wrong).
void VerifyColoring(const SparsityPattern& p, const std::vector<int>& colors, int num_colors) {
  std::vector<int> seen(static_cast<size_t>(p.num_rows()) * std::max(num_colors, 1), -1);
  for (int j = 0; j < p.num_cols(); ++j) {
    for (int s = p.col_ptr()[j]; s < p.col_ptr()[j + 1]; ++s) {
      int& owner = seen[static_cast<size_t>(p.row_index()[s]) * num_colors + colors[j]];
      if (owner >= 0 && owner != j) {
        throw NumericalError("ColoredFiniteDifference: invalid colouring, columns " +
                             std::to_string(owner) + " and " + std::to_string(j) + " share row " +
                             std::to_string(p.row_index()[s]));
      }
      owner = j;
    }
  }
}

}  // namespace

std::string ToString(ColoringOrdering ordering) {
  switch (ordering) {
    case ColoringOrdering::kNatural: return "NATURAL";
    case ColoringOrdering::kLargestFirst: return "LARGEST_FIRST";
    case ColoringOrdering::kSmallestLast: return "SMALLEST_LAST";
    case ColoringOrdering::kIncidenceDegree: return "INCIDENCE_DEGREE";
  }
  return "NATURAL";
}

ColoringOrdering ColoringOrderingFromString(const std::string& name) {
  for (ColoringOrdering o : {ColoringOrdering::kNatural, ColoringOrdering::kLargestFirst,
                             ColoringOrdering::kSmallestLast, ColoringOrdering::kIncidenceDegree}) {
    if (ToString(o) == name) return o;
  }
  throw InputError("coloring ordering '" + name +
                   "' unknown (NATURAL, LARGEST_FIRST, SMALLEST_LAST, INCIDENCE_DEGREE)");
}

std::string ColoredFdOptions::Validate() const {
  if (!(relative_step > 0.0) || !std::isfinite(relative_step) || relative_step > 0.1) {
    return "ColoredFdOptions.relative_step = " + std::to_string(relative_step) +
           " must be in (0, 0.1]";
  }
  return "";
}

ColoredFiniteDifference::ColoredFiniteDifference(Nlp& nlp, ColoredFdOptions options)
    : nlp_(nlp), options_(options) {
  if (!nlp.finalized()) throw InputError("ColoredFiniteDifference: the Nlp is not finalized");
  const std::string problem = options_.Validate();
  if (!problem.empty()) throw InputError(problem);
  const SparsityPattern& p = nlp.jacobian_pattern();
  const int n = p.num_cols(), m = p.num_rows();

  const auto start = std::chrono::steady_clock::now();
  color_of_column_ = ColorColumns(p, options_.ordering);
  num_colors_ = 0;
  for (int j = 0; j < n; ++j) {
    if (p.col_ptr()[j + 1] > p.col_ptr()[j]) {
      num_colors_ = std::max(num_colors_, color_of_column_[j] + 1);
    }
  }
  coloring_seconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  VerifyColoring(p, color_of_column_, num_colors_);

  // Groups of non-empty columns per colour (empty columns need no evaluation).
  group_ptr_.assign(num_colors_ + 1, 0);
  for (int j = 0; j < n; ++j) {
    if (p.col_ptr()[j + 1] > p.col_ptr()[j]) ++group_ptr_[color_of_column_[j] + 1];
  }
  for (int c = 0; c < num_colors_; ++c) group_ptr_[c + 1] += group_ptr_[c];
  group_cols_.assign(group_ptr_[num_colors_], 0);
  std::vector<int> next(group_ptr_.begin(), group_ptr_.end() - 1);
  for (int j = 0; j < n; ++j) {
    if (p.col_ptr()[j + 1] > p.col_ptr()[j]) group_cols_[next[color_of_column_[j]]++] = j;
  }
  x_work_.assign(n, 0.0);
  g_plus_.assign(m, 0.0);
  g_minus_.assign(m, 0.0);
  inv_step_.assign(n, 0.0);
}

bool ColoredFiniteDifference::Evaluate(const double* x, double* values) {
  const SparsityPattern& p = nlp_.jacobian_pattern();
  const int n = p.num_cols();
  const int* col_ptr = p.col_ptr().data();
  const int* row_index = p.row_index().data();
  const double* lower = nlp_.variable_lower().data();
  const double* upper = nlp_.variable_upper().data();
  std::copy(x, x + n, x_work_.begin());
  std::fill(values, values + p.nnz(), 0.0);
  if (!options_.central && num_colors_ > 0 && !nlp_.EvalConstraints(x, g_minus_.data())) {
    return false;
  }
  for (int c = 0; c < num_colors_; ++c) {
    const int* cols = group_cols_.data() + group_ptr_[c];
    const int size = group_ptr_[c + 1] - group_ptr_[c];
    // Plus point (and, for central differences, minus point) of every column of the group.
    for (int k = 0; k < size; ++k) {
      const int j = cols[k];
      const double h = internal::FdStep(x[j], options_.relative_step);
      const internal::FdStencil st =
          options_.central
              ? internal::CentralStencil(x[j], h, lower[j], upper[j], options_.respect_bounds)
              : internal::ForwardStencil(x[j], h, lower[j], upper[j], options_.respect_bounds);
      inv_step_[j] = 1.0 / (st.plus - st.minus);  // the representable step, not the nominal h
      x_work_[j] = st.plus;
      if (!options_.central) {
        // A backward step puts x at the plus end; the base values g(x) are then the plus side.
        inv_step_[j] = st.plus == x[j] ? -inv_step_[j] : inv_step_[j];
        x_work_[j] = st.plus == x[j] ? st.minus : st.plus;
      }
    }
    if (!nlp_.EvalConstraints(x_work_.data(), g_plus_.data())) return false;
    if (options_.central) {
      for (int k = 0; k < size; ++k) {
        const int j = cols[k];
        const double h = internal::FdStep(x[j], options_.relative_step);
        x_work_[j] =
            internal::CentralStencil(x[j], h, lower[j], upper[j], options_.respect_bounds).minus;
      }
      if (!nlp_.EvalConstraints(x_work_.data(), g_minus_.data())) return false;
    }
    for (int k = 0; k < size; ++k) {
      const int j = cols[k];
      x_work_[j] = x[j];
      for (int s = col_ptr[j]; s < col_ptr[j + 1]; ++s) {
        const int r = row_index[s];
        values[s] = (g_plus_[r] - g_minus_[r]) * inv_step_[j];
      }
    }
  }
  return true;
}

int EnableColoredFiniteDifferences(Nlp& nlp, ColoredFdOptions options) {
  auto fd = std::make_shared<ColoredFiniteDifference>(nlp, options);
  nlp.set_jacobian_override(
      [fd](const double* x, double* values) { return fd->Evaluate(x, values); });
  return fd->num_colors();
}

}  // namespace sotp::sparse
