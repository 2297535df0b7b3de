#include "norm_cone.hpp"

#include <CoinFinite.hpp>
#include <cmath>
#include <numbers>

namespace tie::steering {

int LpBlock::addColumn(double lower, double upper, double cost) {
  col_lower_.push_back(lower);
  col_upper_.push_back(upper);
  col_cost_.push_back(cost);
  return first_col_ + columns() - 1;
}

int LpBlock::addRow(double lower, double upper, const std::vector<Entry>& entries) {
  for (const Entry& e : entries) {
    indices_.push_back(e.column);
    values_.push_back(e.value);
  }
  row_starts_.push_back(static_cast<CoinBigIndex>(indices_.size()));
  row_lower_.push_back(lower);
  row_upper_.push_back(upper);
  return first_row_ + rows() - 1;
}

int LpBlock::addRow(double lower, double upper, std::initializer_list<Entry> entries) {
  return addRow(lower, upper, std::vector<Entry>(entries));
}

void LpBlock::appendTo(ClpSimplex& model) const {
  if (columns() > 0) {
    const std::vector<CoinBigIndex> starts(col_lower_.size() + 1, 0);
    const int no_row = 0;
    const double no_value = 0.0;
    model.addColumns(columns(), col_lower_.data(), col_upper_.data(), col_cost_.data(),
                     starts.data(), &no_row, &no_value);
  }
  if (rows() > 0) {
    model.addRows(rows(), row_lower_.data(), row_upper_.data(), row_starts_.data(), indices_.data(),
                  values_.data());
  }
  for (int c = first_col_; c < model.getNumCols(); ++c) {
    const bool free = model.getColLower()[c] < -1e300 && model.getColUpper()[c] > 1e300;
    model.setColumnStatus(c, free ? ClpSimplex::isFree : ClpSimplex::atLowerBound);
  }
  for (int r = first_row_; r < model.getNumRows(); ++r) model.setRowStatus(r, ClpSimplex::basic);
}

namespace {

const double kNoBound = COIN_DBL_MAX;

struct Input {
  int column;
  bool nonnegative;  // a lower node's bound: |x| = x
};

// xi >= |x| as one or two rows.
void addAbove(LpBlock& block, int xi, Input x) {
  block.addRow(0.0, kNoBound, {{xi, 1.0}, {x.column, -1.0}});
  if (!x.nonnegative) block.addRow(0.0, kNoBound, {{xi, 1.0}, {x.column, 1.0}});
}

int addCone(LpBlock& block, Input a, Input b, int levels) {
  int xi = block.addColumn(0.0, kNoBound), eta = block.addColumn(0.0, kNoBound);
  addAbove(block, xi, a);
  addAbove(block, eta, b);
  for (int j = 1; j <= levels; ++j) {
    const double theta = std::numbers::pi / std::ldexp(1.0, j + 1);
    const double c = std::cos(theta), s = std::sin(theta);
    const int next_xi = block.addColumn(0.0, kNoBound), next_eta = block.addColumn(0.0, kNoBound);
    block.addRow(0.0, 0.0, {{next_xi, 1.0}, {xi, -c}, {eta, -s}});
    block.addRow(0.0, kNoBound, {{next_eta, 1.0}, {xi, s}, {eta, -c}});
    block.addRow(0.0, kNoBound, {{next_eta, 1.0}, {xi, -s}, {eta, c}});
    xi = next_xi;
    eta = next_eta;
  }
  block.addRow(-kNoBound, 0.0,
               {{eta, 1.0}, {xi, -std::tan(std::numbers::pi / std::ldexp(1.0, levels + 1))}});
  return xi;
}

}  // namespace

NormTree addNormTree(LpBlock& block, const std::vector<int>& columns, int levels) {
  std::vector<Input> layer;
  for (const int c : columns) layer.push_back({c, false});
  NormTree tree;
  if (layer.size() == 1) {
    tree.root = block.addColumn(0.0, kNoBound);
    addAbove(block, tree.root, layer[0]);
    return tree;
  }
  const double level_factor = 1.0 / std::cos(std::numbers::pi / std::ldexp(1.0, levels + 1));
  while (layer.size() > 1) {
    std::vector<Input> next;
    for (std::size_t i = 0; i + 1 < layer.size(); i += 2)
      next.push_back({addCone(block, layer[i], layer[i + 1], levels), true});
    if (layer.size() % 2 == 1) next.push_back(layer.back());
    layer = std::move(next);
    tree.factor *= level_factor;
  }
  tree.root = layer[0].column;
  return tree;
}

}  // namespace tie::steering
