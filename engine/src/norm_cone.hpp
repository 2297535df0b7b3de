#pragma once
// Polyhedral approximation of the Euclidean norm for the steering LP (docs/steering.md, "The
// ball as a polytope"), after Ben-Tal and Nemirovski: the 2-D cone sqrt(a^2 + b^2) <= t is
//   xi_0 >= |a|, eta_0 >= |b|,
//   xi_j = cos(theta_j) xi_{j-1} + sin(theta_j) eta_{j-1},
//   eta_j >= |-sin(theta_j) xi_{j-1} + cos(theta_j) eta_{j-1}|,  theta_j = pi / 2^(j+1), j = 1..L,
//   eta_L <= tan(pi / 2^(L+1)) xi_L,  xi_L <= t.
// Each level halves the angle of (xi, eta): every point of the cone has such xi, eta (so the
// polytope contains the cone: an OUTER approximation when t = r), and every feasible point has
// sqrt(a^2 + b^2) <= xi_L / cos(pi / 2^(L+1)) (so t = r cos(...) gives an INNER one). Norms of
// more coordinates are a binary tree of such cones over the coordinates' norms; the factor is
// then (1 / cos(pi / 2^(L+1)))^depth, depth = ceil(log2 k). One structure serves both
// directions: only the bound on the root changes.
#include <ClpSimplex.hpp>
#include <vector>

namespace tie::steering {

// Columns and rows appended to a CLP model in one go (columns first: the rows refer to them).
class LpBlock {
 public:
  explicit LpBlock(const ClpSimplex& model)
      : first_col_(model.getNumCols()), first_row_(model.getNumRows()) {}
  int addColumn(double lower, double upper, double cost = 0.0);
  struct Entry {
    int column;
    double value;
  };
  int addRow(double lower, double upper, std::initializer_list<Entry> entries);
  int addRow(double lower, double upper, const std::vector<Entry>& entries);
  int firstColumn() const { return first_col_; }
  int firstRow() const { return first_row_; }
  int columns() const { return static_cast<int>(col_lower_.size()); }
  int rows() const { return static_cast<int>(row_lower_.size()); }
  // Appends everything; the new rows' slacks are basic and the new columns nonbasic.
  void appendTo(ClpSimplex& model) const;

 private:
  int first_col_, first_row_;
  std::vector<double> col_lower_, col_upper_, col_cost_;
  std::vector<double> row_lower_, row_upper_, values_;
  std::vector<int> indices_;
  std::vector<CoinBigIndex> row_starts_{0};
};

struct NormTree {
  int root = -1;        // column bounding the norm from above (>= 0)
  double factor = 1.0;  // norm <= factor x root value for every feasible point
};

// The norm of `columns` (each any real) bounded by a new column, the root, through cones of
// `levels` levels. The root's bounds are [0, +inf); the caller bounds it.
NormTree addNormTree(LpBlock& block, const std::vector<int>& columns, int levels);

}  // namespace tie::steering
