// Reader of CBF files; the format and the map to qshape's standard form are documented in
// qshape/solver/io/cbf_format.hpp.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/svec_scaling.hpp"
#include "io/text_scanner.hpp"
#include "qshape/solver/io/cbf_format.hpp"

namespace qshape::solver::io {
namespace {

using detail::TextScanner;
using Triplet = Eigen::Triplet<double, int>;
using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

enum class CbfCone { free, zero, nonnegative, nonpositive, quadratic, rotated_quadratic };

struct Chunk {
  CbfCone cone = CbfCone::free;
  Index dim = 0;
};

// Everything the file states, indexed as the file indexes it.
struct CbfModel {
  int version = 0;
  ObjectiveSense sense = ObjectiveSense::minimize;
  bool has_var = false, has_con = false, has_psdvar = false, has_psdcon = false;
  Index num_scalars = 0;  // n of VAR
  std::vector<Chunk> var_chunks;
  Index num_constraints = 0;  // m of CON
  std::vector<Chunk> con_chunks;
  std::vector<Index> psdvar_order;   // order of each PSD variable
  std::vector<Index> psdvar_column;  // its first column in qshape's x
  std::vector<Index> psdcon_order;
  std::vector<Index> psdcon_row;  // its first row among the PSDCON rows
  Index num_columns = 0;          // n + sum of svec sizes of the PSD variables
  Index num_psdcon_rows = 0;

  Vector c;  // objective over qshape's x
  double objective_constant = 0.0;
  std::vector<Triplet> con_coefficients;  // g = M x + con_constant, M is m x num_columns
  Vector con_constant;
  std::vector<Triplet> psdcon_coefficients;  // rows of svec(sum x_j H_ij), columns j (scalars)
  Vector psdcon_constant;                    // svec(D_i) stacked
};

// Remembers the line of each position of a section, to reject positions given twice.
class DuplicateGuard {
 public:
  void check(const TextScanner& scanner, std::int64_t key, const std::string& what) {
    const auto [where, inserted] = lines_.try_emplace(key, scanner.line_number());
    if (!inserted)
      scanner.fail(what + " was already given at line " + std::to_string(where->second));
  }

 private:
  std::unordered_map<std::int64_t, int> lines_;
};

bool is_keyword(std::string_view token) {
  static constexpr std::string_view keywords[] = {
      "VER",    "OBJSENSE",  "PSDVAR",    "VAR",       "INT",       "PSDCON",
      "CON",    "OBJFCOORD", "OBJACOORD", "OBJBCOORD", "FCOORD",    "ACOORD",
      "BCOORD", "HCOORD",    "DCOORD",    "POWCONES",  "POW*CONES", "CHANGE"};
  for (const std::string_view keyword : keywords)
    if (token == keyword) return true;
  return false;
}

class CbfParser {
 public:
  CbfParser(std::string_view text, const std::string& source, const CbfReadOptions& options)
      : scanner_(text, source), limits_(options.limits) {}

  CbfModel parse() {
    while (next_content_line()) {
      const auto& tokens = scanner_.tokens();
      const std::string keyword(tokens.front());
      if (tokens.size() != 1)
        scanner_.fail("expected a section keyword alone on its line, found '" +
                      std::string(scanner_.line()) + "'");
      if (model_.version == 0 && keyword != "VER")
        scanner_.fail("the file must start with VER, found " + keyword);
      dispatch(keyword);
    }
    if (model_.version == 0) scanner_.fail("empty file: no VER section");
    if (!model_.has_var && !model_.has_psdvar)
      scanner_.fail("no VAR or PSDVAR section: no variables");
    ensure_columns();
    return std::move(model_);
  }

 private:
  // Next line that is neither blank nor a '#' comment; false at the end of the text.
  bool next_content_line() {
    while (scanner_.next_nonblank_line()) {
      if (scanner_.tokens().front().front() != '#') return true;
    }
    return false;
  }

  // The next data line of `section`, which must hold `fields` tokens.
  const std::vector<std::string_view>& data_line(const std::string& section, std::size_t fields,
                                                 const std::string& progress) {
    if (!next_content_line())
      scanner_.fail("unexpected end of file in " + section + " (" + progress + ")");
    const auto& tokens = scanner_.tokens();
    if (tokens.size() == 1 && is_keyword(tokens.front()))
      scanner_.fail(section + ": found keyword " + std::string(tokens.front()) + " but " +
                    progress);
    if (tokens.size() != fields)
      scanner_.fail(section + ": expected " + std::to_string(fields) + " fields, found " +
                    std::to_string(tokens.size()));
    return tokens;
  }

  Index count(std::string_view token, const std::string& what, Index minimum = 0) {
    const std::int64_t value = scanner_.parse_integer(token, what);
    if (value < minimum)
      scanner_.fail(what + " must be at least " + std::to_string(minimum) + ", found " +
                    std::to_string(value));
    if (value > limits_.max_rows)
      scanner_.fail(what + " " + std::to_string(value) + " exceeds the reader limit " +
                    std::to_string(limits_.max_rows) + " (ReadLimits::max_rows)");
    return static_cast<Index>(value);
  }

  Index index(std::string_view token, const std::string& what, Index size) {
    const std::int64_t value = scanner_.parse_integer(token, what);
    if (value < 0 || value >= size)
      scanner_.fail(what + " = " + std::to_string(value) + " is outside 0.." +
                    std::to_string(size - 1));
    return static_cast<Index>(value);
  }

  // The layout of x and s is fixed by the first data section; structure may not follow it.
  void require_structure_open(const std::string& section) {
    if (columns_fixed_)
      scanner_.fail(section +
                    " comes after a data section; structural sections (VAR, CON, "
                    "PSDVAR, PSDCON) must come first");
  }

  void once(bool& seen, const std::string& section) {
    if (seen) scanner_.fail(section + " appears twice");
    seen = true;
  }

  void dispatch(const std::string& keyword) {
    if (keyword == "VER") return read_version();
    if (keyword == "OBJSENSE") return read_sense();
    if (keyword == "VAR")
      return read_chunks("VAR", model_.has_var, model_.num_scalars, model_.var_chunks);
    if (keyword == "CON")
      return read_chunks("CON", model_.has_con, model_.num_constraints, model_.con_chunks);
    if (keyword == "PSDVAR") return read_orders("PSDVAR", model_.has_psdvar, model_.psdvar_order);
    if (keyword == "PSDCON") return read_orders("PSDCON", model_.has_psdcon, model_.psdcon_order);
    if (keyword == "INT") scanner_.fail("INT: integer variables are not supported");
    if (keyword == "OBJACOORD") return read_objacoord();
    if (keyword == "OBJBCOORD") return read_objbcoord();
    if (keyword == "OBJFCOORD") return read_objfcoord();
    if (keyword == "ACOORD") return read_acoord();
    if (keyword == "BCOORD") return read_bcoord();
    if (keyword == "FCOORD") return read_fcoord();
    if (keyword == "HCOORD") return read_hcoord();
    if (keyword == "DCOORD") return read_dcoord();
    if (keyword == "POWCONES" || keyword == "POW*CONES" || keyword == "CHANGE")
      scanner_.fail(keyword + ": section not supported (power cones / parametric files)");
    scanner_.fail("unknown keyword '" + keyword + "'");
  }

  void read_version() {
    bool seen = model_.version != 0;
    once(seen, "VER");
    const auto& tokens = data_line("VER", 1, "the version number is missing");
    const std::int64_t version = scanner_.parse_integer(tokens[0], "VER");
    if (version < 1 || version > 3)
      scanner_.fail("VER: version " + std::to_string(version) + " is not supported (1 to 3)");
    model_.version = static_cast<int>(version);
  }

  void read_sense() {
    once(has_sense_, "OBJSENSE");
    const auto& tokens = data_line("OBJSENSE", 1, "MIN or MAX is missing");
    if (tokens[0] == "MIN") {
      model_.sense = ObjectiveSense::minimize;
    } else if (tokens[0] == "MAX") {
      model_.sense = ObjectiveSense::maximize;
    } else {
      scanner_.fail("OBJSENSE: expected MIN or MAX, found '" + std::string(tokens[0]) + "'");
    }
  }

  CbfCone cone_kind(std::string_view name) {
    if (name == "F") return CbfCone::free;
    if (name == "L=") return CbfCone::zero;
    if (name == "L+") return CbfCone::nonnegative;
    if (name == "L-") return CbfCone::nonpositive;
    if (name == "Q") return CbfCone::quadratic;
    if (name == "QR") return CbfCone::rotated_quadratic;
    scanner_.fail("cone '" + std::string(name) +
                  "' is not supported (F, L=, L+, L-, Q and QR are)");
  }

  void read_chunks(const std::string& section, bool& seen, Index& total,
                   std::vector<Chunk>& chunks) {
    once(seen, section);
    require_structure_open(section);
    const auto& header = data_line(section, 2, "the line 'size chunks' is missing");
    total = count(header[0], section + " size");
    const Index num_chunks = count(header[1], section + " number of cones");
    Index sum = 0;
    for (Index k = 0; k < num_chunks; ++k) {
      const std::string progress =
          std::to_string(k) + " of " + std::to_string(num_chunks) + " cones were given";
      const auto& tokens = data_line(section, 2, progress);
      const CbfCone cone = cone_kind(tokens[0]);
      const Index minimum = cone == CbfCone::rotated_quadratic ? 2 : 1;
      const Index dim = count(tokens[1], section + " cone size", minimum);
      sum += dim;
      if (sum > total)
        scanner_.fail(section + ": cone sizes add up to more than " + std::to_string(total));
      chunks.push_back({cone, dim});
    }
    if (sum != total)
      scanner_.fail(section + ": cone sizes add up to " + std::to_string(sum) +
                    " but the size is " + std::to_string(total));
  }

  void read_orders(const std::string& section, bool& seen, std::vector<Index>& orders) {
    once(seen, section);
    require_structure_open(section);
    const auto& header = data_line(section, 1, "the number of matrices is missing");
    const Index num = count(header[0], section + " number of matrices");
    Index rows = 0;
    for (Index k = 0; k < num; ++k) {
      const std::string progress =
          std::to_string(k) + " of " + std::to_string(num) + " orders were given";
      const auto& tokens = data_line(section, 1, progress);
      const Index order = count(tokens[0], section + " matrix order", 1);
      rows += svec_size(order);
      if (rows > limits_.max_rows)
        scanner_.fail(section + ": the matrices have more than " +
                      std::to_string(limits_.max_rows) + " svec entries (ReadLimits::max_rows)");
      orders.push_back(order);
    }
  }

  // Fixes the column layout [x; svec(X_1); ...] on first use by a data section.
  void ensure_columns() {
    if (columns_fixed_) return;
    columns_fixed_ = true;
    Index column = model_.num_scalars;
    for (const Index order : model_.psdvar_order) {
      model_.psdvar_column.push_back(column);
      column += svec_size(order);
    }
    if (column > limits_.max_rows)
      scanner_.fail("more than " + std::to_string(limits_.max_rows) +
                    " variables (ReadLimits::max_rows)");
    model_.num_columns = column;
    model_.c = Vector::Zero(column);
    model_.con_constant = Vector::Zero(model_.num_constraints);
    Index row = 0;
    for (const Index order : model_.psdcon_order) {
      model_.psdcon_row.push_back(row);
      row += svec_size(order);
    }
    model_.num_psdcon_rows = row;
    model_.psdcon_constant = Vector::Zero(row);
  }

  // Data sections need the structural sections they index into.
  void require_before(const std::string& section, std::initializer_list<const char*> needs) {
    for (const char* need : needs) {
      const std::string name(need);
      const bool known = (name == "VAR" && model_.has_var) || (name == "CON" && model_.has_con) ||
                         (name == "PSDVAR" && model_.has_psdvar) ||
                         (name == "PSDCON" && model_.has_psdcon);
      if (!known) scanner_.fail(section + " comes before the " + name + " section it indexes");
    }
    if (columns_fixed_) return;
    ensure_columns();
  }

  // Number of entries announced by the count line of a coordinate section.
  Index entry_count(const std::string& section) {
    const auto& tokens = data_line(section, 1, "the number of entries is missing");
    const std::int64_t value = scanner_.parse_integer(tokens[0], section + " number of entries");
    if (value < 0 || value > limits_.max_entries)
      scanner_.fail(section + " number of entries " + std::to_string(value) +
                    " is negative or exceeds ReadLimits::max_entries");
    return static_cast<Index>(value);
  }

  std::string progress(Index k, Index total) const {
    return std::to_string(total) + " entries were announced and " + std::to_string(k) +
           " were given";
  }

  double value(std::string_view token) { return scanner_.parse_double(token, "value"); }

  // Column of entry (k, l) of PSD variable j, and the factor of <F, X> = svec(F)'svec(X).
  std::pair<Index, double> psd_column(const std::string& section, std::string_view j_token,
                                      std::string_view k_token, std::string_view l_token) {
    const Index j = index(j_token, section + " PSD variable", model_.psdvar_order.size());
    const Index order = model_.psdvar_order[static_cast<std::size_t>(j)];
    const auto [k, l] = matrix_position(section, k_token, l_token, order);
    return {model_.psdvar_column[static_cast<std::size_t>(j)] + svec_index(order, k, l),
            k == l ? 1.0 : M_SQRT2};
  }

  std::pair<Index, Index> matrix_position(const std::string& section, std::string_view k_token,
                                          std::string_view l_token, Index order) {
    const Index k = index(k_token, section + " row k", order);
    const Index l = index(l_token, section + " column l", order);
    if (k < l)
      scanner_.fail(section + ": entry (" + std::to_string(k) + "," + std::to_string(l) +
                    ") is above the diagonal; CBF gives the lower triangle only (k >= l)");
    return {k, l};
  }

  void read_objacoord() {
    require_before("OBJACOORD", {"VAR"});
    const Index total = entry_count("OBJACOORD");
    DuplicateGuard guard;
    for (Index e = 0; e < total; ++e) {
      const auto& t = data_line("OBJACOORD", 2, progress(e, total));
      const Index j = index(t[0], "OBJACOORD variable", model_.num_scalars);
      guard.check(scanner_, j, "OBJACOORD entry " + std::to_string(j));
      model_.c(j) = value(t[1]);
    }
  }

  void read_objbcoord() {
    once(has_objb_, "OBJBCOORD");
    const auto& t = data_line("OBJBCOORD", 1, "the constant is missing");
    model_.objective_constant = value(t[0]);
  }

  void read_objfcoord() {
    require_before("OBJFCOORD", {"PSDVAR"});
    const Index total = entry_count("OBJFCOORD");
    DuplicateGuard guard;
    for (Index e = 0; e < total; ++e) {
      const auto& t = data_line("OBJFCOORD", 4, progress(e, total));
      const auto [column, factor] = psd_column("OBJFCOORD", t[0], t[1], t[2]);
      guard.check(scanner_, column, "OBJFCOORD entry");
      model_.c(column) = factor * value(t[3]);
    }
  }

  void read_acoord() {
    require_before("ACOORD", {"CON", "VAR"});
    const Index total = entry_count("ACOORD");
    DuplicateGuard guard;
    for (Index e = 0; e < total; ++e) {
      const auto& t = data_line("ACOORD", 3, progress(e, total));
      const Index i = index(t[0], "ACOORD constraint", model_.num_constraints);
      const Index j = index(t[1], "ACOORD variable", model_.num_scalars);
      guard.check(scanner_, i * model_.num_columns + j,
                  "ACOORD entry (" + std::to_string(i) + "," + std::to_string(j) + ")");
      push(model_.con_coefficients, i, j, value(t[2]));
    }
  }

  void read_bcoord() {
    require_before("BCOORD", {"CON"});
    const Index total = entry_count("BCOORD");
    DuplicateGuard guard;
    for (Index e = 0; e < total; ++e) {
      const auto& t = data_line("BCOORD", 2, progress(e, total));
      const Index i = index(t[0], "BCOORD constraint", model_.num_constraints);
      guard.check(scanner_, i, "BCOORD entry " + std::to_string(i));
      model_.con_constant(i) = value(t[1]);
    }
  }

  void read_fcoord() {
    require_before("FCOORD", {"CON", "PSDVAR"});
    const Index total = entry_count("FCOORD");
    DuplicateGuard guard;
    for (Index e = 0; e < total; ++e) {
      const auto& t = data_line("FCOORD", 5, progress(e, total));
      const Index i = index(t[0], "FCOORD constraint", model_.num_constraints);
      const auto [column, factor] = psd_column("FCOORD", t[1], t[2], t[3]);
      guard.check(scanner_, i * model_.num_columns + column, "FCOORD entry");
      push(model_.con_coefficients, i, column, factor * value(t[4]));
    }
  }

  // PSDCON i: s = svec(sum_j x_j H_ij + D_i), so G(:, j) = -svec(H_ij) and h = svec(D_i).
  Index psdcon_row(const std::string& section, std::string_view i_token, std::string_view k_token,
                   std::string_view l_token, double& factor) {
    const Index i = index(i_token, section + " PSD constraint", model_.psdcon_order.size());
    const Index order = model_.psdcon_order[static_cast<std::size_t>(i)];
    const auto [k, l] = matrix_position(section, k_token, l_token, order);
    factor = k == l ? 1.0 : M_SQRT2;
    return model_.psdcon_row[static_cast<std::size_t>(i)] + svec_index(order, k, l);
  }

  void read_hcoord() {
    require_before("HCOORD", {"PSDCON", "VAR"});
    const Index total = entry_count("HCOORD");
    DuplicateGuard guard;
    for (Index e = 0; e < total; ++e) {
      const auto& t = data_line("HCOORD", 5, progress(e, total));
      double factor = 1.0;
      const Index row = psdcon_row("HCOORD", t[0], t[2], t[3], factor);
      const Index j = index(t[1], "HCOORD variable", model_.num_scalars);
      guard.check(scanner_, row * (model_.num_scalars + 1) + j, "HCOORD entry");
      push(model_.psdcon_coefficients, row, j, -factor * value(t[4]));
    }
  }

  void read_dcoord() {
    require_before("DCOORD", {"PSDCON"});
    const Index total = entry_count("DCOORD");
    DuplicateGuard guard;
    for (Index e = 0; e < total; ++e) {
      const auto& t = data_line("DCOORD", 4, progress(e, total));
      double factor = 1.0;
      const Index row = psdcon_row("DCOORD", t[0], t[1], t[2], factor);
      guard.check(scanner_, row, "DCOORD entry");
      model_.psdcon_constant(row) = factor * value(t[3]);
    }
  }

  static void push(std::vector<Triplet>& triplets, Index row, Index col, double v) {
    if (v != 0.0) triplets.emplace_back(static_cast<int>(row), static_cast<int>(col), v);
  }

  TextScanner scanner_;
  ReadLimits limits_;
  CbfModel model_;
  bool has_sense_ = false;
  bool has_objb_ = false;
  bool columns_fixed_ = false;
};

// Collects the rows of s (G, h, cones) and of the equalities (A, b) while chunks are mapped.
class StandardFormBuilder {
 public:
  explicit StandardFormBuilder(Index num_columns) : num_columns_(num_columns) {}

  // Maps the chunks of an affine map g = M x + offset (rows in chunk order), as in the header.
  void add_chunks(const std::vector<Chunk>& chunks, const RowMatrix& M, const Vector& offset) {
    Index r = 0;
    for (const Chunk& chunk : chunks) {
      switch (chunk.cone) {
        case CbfCone::free:
          break;
        case CbfCone::zero:
          for (Index k = 0; k < chunk.dim; ++k) add_equality(M, offset, r + k);
          break;
        case CbfCone::nonnegative:
        case CbfCone::nonpositive: {
          const double sign = chunk.cone == CbfCone::nonnegative ? 1.0 : -1.0;
          for (Index k = 0; k < chunk.dim; ++k) add_cone_row(M, offset, {{r + k, sign}});
          cones_.push_back({ConeKind::nonnegative, chunk.dim});
          break;
        }
        case CbfCone::quadratic:
          for (Index k = 0; k < chunk.dim; ++k) add_cone_row(M, offset, {{r + k, 1.0}});
          cones_.push_back({ConeKind::second_order, chunk.dim});
          break;
        case CbfCone::rotated_quadratic:
          // 2uv >= |w|^2 with u, v >= 0  <=>  ((u+v)/sqrt2, (u-v)/sqrt2, w) in Q.
          add_cone_row(M, offset, {{r, M_SQRT1_2}, {r + 1, M_SQRT1_2}});
          add_cone_row(M, offset, {{r, M_SQRT1_2}, {r + 1, -M_SQRT1_2}});
          for (Index k = 2; k < chunk.dim; ++k) add_cone_row(M, offset, {{r + k, 1.0}});
          cones_.push_back({ConeKind::second_order, chunk.dim});
          break;
      }
      r += chunk.dim;
    }
  }

  // Psd cones of the given orders on consecutive rows; `g` rows count from the first of them.
  void add_psd_rows(const std::vector<Index>& orders, const std::vector<Triplet>& g,
                    const Vector& h) {
    for (const Triplet& t : g)
      g_.emplace_back(static_cast<int>(rows_ + t.row()), t.col(), t.value());
    for (Index k = 0; k < h.size(); ++k) h_.push_back(h(k));
    rows_ += h.size();
    for (const Index order : orders) cones_.push_back({ConeKind::psd, order});
  }

  ConicProblem finish() {
    ConicProblem problem;
    problem.G.resize(rows_, num_columns_);
    problem.G.setFromTriplets(g_.begin(), g_.end());
    problem.h = Eigen::Map<const Vector>(h_.data(), static_cast<Index>(h_.size()));
    problem.A.resize(static_cast<Index>(b_.size()), num_columns_);
    problem.A.setFromTriplets(a_.begin(), a_.end());
    problem.b = Eigen::Map<const Vector>(b_.data(), static_cast<Index>(b_.size()));
    problem.cones = std::move(cones_);
    return problem;
  }

 private:
  // s_row = sum_k weight_k g_{r_k}: G row = -sum w M_r, h = sum w offset_r (s = h - G x).
  void add_cone_row(const RowMatrix& M, const Vector& offset,
                    std::initializer_list<std::pair<Index, double>> combination) {
    double h = 0.0;
    for (const auto& [r, weight] : combination) {
      for (RowMatrix::InnerIterator it(M, r); it; ++it)
        g_.emplace_back(static_cast<int>(rows_), it.col(), -weight * it.value());
      h += weight * offset(r);
    }
    h_.push_back(h);
    ++rows_;
  }

  // g_r = 0:  M_r x = -offset_r.
  void add_equality(const RowMatrix& M, const Vector& offset, Index r) {
    for (RowMatrix::InnerIterator it(M, r); it; ++it)
      a_.emplace_back(static_cast<int>(b_.size()), it.col(), it.value());
    b_.push_back(-offset(r));
  }

  Index num_columns_;
  Index rows_ = 0;
  std::vector<Triplet> g_, a_;
  std::vector<double> h_, b_;
  std::vector<ConeSpec> cones_;
};

ConicProblem to_standard_form(const CbfModel& model) {
  const Index n = model.num_scalars;
  StandardFormBuilder builder(model.num_columns);

  std::vector<Triplet> identity;  // g = x on the scalar columns
  for (Index j = 0; j < n; ++j)
    identity.emplace_back(static_cast<int>(j), static_cast<int>(j), 1.0);
  RowMatrix var_map(n, model.num_columns);
  var_map.setFromTriplets(identity.begin(), identity.end());
  builder.add_chunks(model.var_chunks, var_map, Vector::Zero(n));

  // PSD variables: s = svec(X_j), G = -I on their columns (they follow the scalars).
  std::vector<Triplet> minus_identity;
  for (Index k = n; k < model.num_columns; ++k)
    minus_identity.emplace_back(static_cast<int>(k - n), static_cast<int>(k), -1.0);
  builder.add_psd_rows(model.psdvar_order, minus_identity, Vector::Zero(model.num_columns - n));

  RowMatrix con_map(model.num_constraints, model.num_columns);
  con_map.setFromTriplets(model.con_coefficients.begin(), model.con_coefficients.end());
  builder.add_chunks(model.con_chunks, con_map, model.con_constant);

  builder.add_psd_rows(model.psdcon_order, model.psdcon_coefficients, model.psdcon_constant);

  ConicProblem problem = builder.finish();
  const double sign = model.sense == ObjectiveSense::maximize ? -1.0 : 1.0;
  problem.c = sign * model.c;
  problem.objective_offset = sign * model.objective_constant;
  return problem;
}

}  // namespace

void CbfReadOptions::validate() const {
  limits.validate();
}

ProblemFile parse_cbf(std::string_view text, const std::string& source_name,
                      const CbfReadOptions& options) {
  options.validate();
  CbfParser parser(text, source_name, options);
  const CbfModel model = parser.parse();
  ProblemFile file{to_standard_form(model), model.sense};
  file.problem.name = source_name;
  return file;
}

ProblemFile read_cbf_file(const std::filesystem::path& path, const CbfReadOptions& options) {
  ProblemFile file = parse_cbf(read_text_file(path), path.filename().string(), options);
  file.problem.name = path.stem().string();
  return file;
}

}  // namespace qshape::solver::io
