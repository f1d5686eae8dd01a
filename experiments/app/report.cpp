#include "experiments/app/report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <sstream>
#include <vector>

#include "core/model/error.hpp"
#include "experiments/app/install_paths.hpp"
#include "experiments/app/results_io.hpp"
#include "experiments/scenes/robot_environment.hpp"
#include "experiments/app/runner.hpp"
#include "experiments/scenes/yaml_document.hpp"

#ifndef RITSTAR_SOURCE_DIR
#define RITSTAR_SOURCE_DIR "."
#endif

namespace ritstar {
namespace fs = std::filesystem;
namespace {

// tables.tex is laid out for the IEEE two-column page (the RIT* paper's): a column is 3.5 in
// wide, the text 7.16 in; one table holds at most kLatexMaxColumns data columns.
constexpr double kColumnWidthIn = 3.5;
constexpr double kPageWidthIn = 7.16;
constexpr std::size_t kLatexMaxColumns = 8;

// One group of trials: an (environment, planner label) pair, in first-seen order.
struct Group {
  std::string env, planner;
  std::vector<const std::vector<std::string>*> rows;
};

std::vector<Group> group_rows(const CsvTable& t) {
  std::vector<Group> groups;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const auto& row : t.rows) {
    const auto key = std::make_pair(row[0], row[1]);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, groups.size()).first;
      groups.push_back({row[0], row[1], {}});
    }
    groups[it->second].rows.push_back(&row);
  }
  return groups;
}

std::vector<double> values(const Group& g, const CsvTable& t, const std::string& column, bool successful_only = true) {
  const int c = t.column(column);
  const int success = t.column("success");
  std::vector<double> out;
  for (const auto* row : g.rows) {
    if (successful_only && (*row)[static_cast<std::size_t>(success)] != "1") continue;
    out.push_back(field_number((*row)[static_cast<std::size_t>(c)]));
  }
  return out;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return NAN;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

struct Cell {
  double value = NAN;       // NaN: not compared for "best"; otherwise its printed number counts
  std::string text;         // ours
  std::string paper;        // the paper's value, or empty
};

// A table with one row per planner label and one column per (environment, metric). The best value
// per column (lowest, or highest where higher_is_better) is bold.
struct Layout {
  std::string title;
  std::string row_heading = "planner";
  std::vector<std::string> column_names;
  std::vector<bool> higher_is_better;
  std::vector<std::string> row_names;
  std::vector<std::vector<Cell>> cells;  // [row][column]
  // build_layout's tables: column e * metrics.size() + m is environment e's metric m; empty for
  // the others. tables.tex prints these transposed (one row per environment and planner).
  std::vector<std::string> envs, metrics;
  std::string caption_note;  // plain text: below the Markdown table, appended to the LaTeX caption
};

// The number a cell prints (its text up to " ±" or "%"), NaN for a cell that is not compared or
// prints no number ("-"). "Best" compares these, so values that print alike tie.
double printed_value(const Cell& cell) {
  if (std::isnan(cell.value)) return NAN;
  char* end = nullptr;
  const double v = std::strtod(cell.text.c_str(), &end);
  return end == cell.text.c_str() ? NAN : v;
}

// Whether cell (r, c) holds the column's best printed value (ties are all best; a missing value
// never is).
bool is_best(const Layout& l, std::size_t r, std::size_t c) {
  const double value = printed_value(l.cells[r][c]);
  if (std::isnan(value)) return false;
  for (std::size_t o = 0; o < l.row_names.size(); ++o) {
    const double other = printed_value(l.cells[o][c]);
    if (!std::isnan(other) && (l.higher_is_better[c] ? other > value : other < value)) return false;
  }
  return true;
}

std::string render_markdown(const Layout& l) {
  std::ostringstream out;
  out << "### " << l.title << "\n\n| " << l.row_heading << " |";
  for (const auto& c : l.column_names) out << " " << c << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < l.column_names.size(); ++i) out << "---:|";
  out << "\n";
  for (std::size_t r = 0; r < l.row_names.size(); ++r) {
    out << "| " << l.row_names[r] << " |";
    for (std::size_t c = 0; c < l.column_names.size(); ++c) {
      const Cell& cell = l.cells[r][c];
      const bool best = is_best(l, r, c);
      out << " " << (best ? "**" + cell.text + "**" : cell.text);
      if (!cell.paper.empty()) out << " (paper " << cell.paper << ")";
      out << " |";
    }
    out << "\n";
  }
  if (!l.caption_note.empty()) out << "\n" << l.caption_note << "\n";
  return out.str();
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '^') {
      out += "\\textasciicircum{}";
      continue;
    }
    if (s.compare(i, 2, "\u00b1") == 0) {  // UTF-8 plus-minus
      out += "$\\pm$";
      ++i;
      continue;
    }
    if (c == '_' || c == '%' || c == '&' || c == '#') out += '\\';
    out += c;
  }
  return out;
}

// "tab:ritstar-<words of the title before its colon or bracket>", for \label and \ref.
std::string latex_label(const std::string& title) {
  std::string slug;
  for (char c : title.substr(0, title.find_first_of(":("))) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!slug.empty() && slug.back() != '-')
      slug += '-';
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return "tab:ritstar-" + slug;
}

std::string latex_cell(const Layout& l, std::size_t r, std::size_t c) {
  const Cell& cell = l.cells[r][c];
  std::string out = is_best(l, r, c) ? "\\textbf{" + latex_escape(cell.text) + "}" : latex_escape(cell.text);
  if (!cell.paper.empty()) out += " (" + cell.paper + ")";
  return out;
}

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// A heading of several words as a right-aligned stack of lines, so that its column is no wider
// than its numbers need.
std::string latex_stacked(const std::string& heading) {
  if (heading.find(' ') == std::string::npos) return heading;
  // Lines of up to 10 characters (a word longer than that stays whole).
  std::vector<std::string> lines;
  std::stringstream words(heading);
  for (std::string word; words >> word;) {
    if (!lines.empty() && lines.back().size() + 1 + word.size() <= 10)
      lines.back() += " " + word;
    else
      lines.push_back(word);
  }
  std::string out = "\\begin{tabular}[b]{@{}r@{}}";
  for (std::size_t i = 0; i < lines.size(); ++i) out += (i ? "\\\\" : "") + lines[i];
  return out + "\\end{tabular}";
}

// The printed width of LaTeX text at \footnotesize, estimated from its characters: about 4.3 pt a
// character (digits are 4 pt), in inches. Enough to choose one or two columns and where to split.
double text_width_in(const std::string& text) {
  std::size_t characters = 0;
  for (unsigned char c : text) characters += (c & 0xC0) != 0x80;  // UTF-8: count code points
  return static_cast<double>(characters) * 4.3 / 72.0;
}

// Column c's width with its padding (2 \tabcolsep = 12 pt): its widest cell (ours and the
// paper's value) or the widest line of its (stacked) heading. Rows `rows` only (empty: all).
double column_width_in(const Layout& l, std::size_t c, const std::vector<std::size_t>& rows) {
  double width = 0.0;
  // latex_stacked's lines: up to 10 characters, or one longer word.
  std::stringstream words(l.column_names[c]);
  for (std::string word; words >> word;) width = std::max(width, text_width_in(word));
  width = std::max(width, std::min(text_width_in(l.column_names[c]), text_width_in("0123456789")));
  for (std::size_t r = 0; r < l.row_names.size(); ++r) {
    if (!rows.empty() && std::find(rows.begin(), rows.end(), r) == rows.end()) continue;
    const Cell& cell = l.cells[r][c];
    width = std::max(width, text_width_in(cell.text + (cell.paper.empty() ? "" : " (" + cell.paper + ")")));
  }
  return width + 12.0 / 72.0;
}

double names_width_in(const Layout& l, const std::vector<std::string>& extra) {
  double width = text_width_in(l.row_heading);
  for (const auto& name : l.row_names) width = std::max(width, text_width_in(name));
  for (const auto& name : extra) width = std::max(width, text_width_in(name) - 0.1);  // \multicolumn spans
  return width + 6.0 / 72.0;  // one \tabcolsep: the outer ones are @{}
}

// One booktabs table: the float, its caption and label, and the tabular of `body` (rows ending in
// \\) under `head`, with `columns` (the tabular's column spec). A table wider than one column of
// the page (kColumnWidthIn) becomes a table* across both.
std::string latex_float(const std::string& caption, const std::string& label, const std::string& columns,
                        double width_in, const std::string& head, const std::string& body) {
  const std::string env = width_in > kColumnWidthIn ? "table*" : "table";
  return "\\begin{" + env + "}[t]\n\\centering\n\\footnotesize\n\\caption{" + caption + "}\n\\label{" + label +
         "}\n\\begin{tabular}{@{}" + columns + "@{}}\n\\toprule\n" + head + "\\midrule\n" + body +
         "\\bottomrule\n\\end{tabular}\n\\end{" + env + "}\n";
}

// tables.tex: every layout as booktabs tables with a caption and a label. A benchmark-style layout
// (one column per environment and metric, 21 and more columns) is transposed: one block of rows
// per environment, one row per planner, one column per metric, bold the best of each
// environment. Any other layout wider than the page (kPageWidthIn) or than kLatexMaxColumns data
// columns is split into tables that fit, the row names repeated.
std::string render_latex(const Layout& l) {
  const std::string caption_tail =
      (l.caption_note.empty() ? "" : " " + latex_escape(l.caption_note)) +
      (l.envs.empty() ? "" : " \\textbf{Bold}: best per environment and column, compared as printed (ties all bold).");
  std::ostringstream out;
  out << "% " << l.title << "\n";
  if (!l.envs.empty()) {
    const std::size_t m = l.metrics.size();
    // The environment heads its block of rows, so that the table has one column of names.
    std::string head = latex_escape(capitalised(l.row_heading));
    for (const auto& name : l.metrics) head += " & " + latex_stacked(latex_escape(name));
    head += " \\\\\n";
    std::string body;
    std::vector<double> widths(m, 0.0);
    for (std::size_t e = 0; e < l.envs.size(); ++e) {
      if (e) body += "\\midrule\n";
      body += "\\multicolumn{" + std::to_string(m + 1) + "}{@{}l}{\\emph{" + latex_escape(l.envs[e]) + "}} \\\\\n";
      for (std::size_t r = 0; r < l.row_names.size(); ++r) {
        bool present = false;  // a planner this environment did not run is left out
        for (std::size_t k = 0; k < m; ++k) present = present || l.cells[r][e * m + k].text != "-";
        if (!present) continue;
        body += latex_escape(l.row_names[r]);
        for (std::size_t k = 0; k < m; ++k) {
          body += " & " + latex_cell(l, r, e * m + k);
          widths[k] = std::max(widths[k], column_width_in(l, e * m + k, {r}));
        }
        body += " \\\\\n";
      }
    }
    double width = names_width_in(l, {});
    for (double w : widths) width += w;
    out << latex_float(latex_escape(l.title) + "." + caption_tail, latex_label(l.title), "l" + std::string(m, 'r'),
                       width, head, body);
    return out.str();
  }
  // Parts: consecutive columns while they fit `limit`; the page first, then the narrowest limit
  // that needs no more parts, so that the parts are about equally wide.
  const double names = names_width_in(l, {});
  const auto split_at = [&](double limit) {
    std::vector<std::pair<std::size_t, std::size_t>> parts;
    double width = names;
    for (std::size_t c = 0; c < l.column_names.size(); ++c) {
      const double w = column_width_in(l, c, {});
      if (parts.empty() || width + w > limit || parts.back().second - parts.back().first >= kLatexMaxColumns) {
        parts.emplace_back(c, c);
        width = names;
      }
      parts.back().second = c + 1;
      width += w;
    }
    return parts;
  };
  auto parts = split_at(kPageWidthIn);
  for (double limit = kColumnWidthIn; parts.size() > 1 && limit < kPageWidthIn; limit += 0.1) {
    const auto balanced = split_at(limit);
    if (balanced.size() <= parts.size()) {
      parts = balanced;
      break;
    }
  }
  for (std::size_t part = 0; part < parts.size(); ++part) {
    const auto [begin, end] = parts[part];
    std::string head = latex_escape(capitalised(l.row_heading));
    double part_width = names;
    for (std::size_t c = begin; c < end; ++c) {
      head += " & " + latex_stacked(latex_escape(l.column_names[c]));
      part_width += column_width_in(l, c, {});
    }
    head += " \\\\\n";
    std::string body;
    for (std::size_t r = 0; r < l.row_names.size(); ++r) {
      body += latex_escape(l.row_names[r]);
      for (std::size_t c = begin; c < end; ++c) body += " & " + latex_cell(l, r, c);
      body += " \\\\\n";
    }
    const bool split = parts.size() > 1;
    const std::string of =
        split ? " (part " + std::to_string(part + 1) + " of " + std::to_string(parts.size()) + ")" : "";
    const std::string label = latex_label(l.title) + (split ? "-" + std::to_string(part + 1) : "");
    out << latex_float(latex_escape(l.title) + of + "." + caption_tail, label, "l" + std::string(end - begin, 'r'),
                       part_width, head, body);
  }
  return out.str();
}

using PaperValues = std::map<std::string, double>;  // "env/planner/column" -> value

PaperValues read_paper(const fs::path& campaign) {
  PaperValues paper;
  if (!fs::exists(campaign)) return paper;
  const YamlNode root = YamlNode::load_file(campaign.string());
  if (!root.has("paper") || !root["paper"].is_sequence()) return paper;
  const YamlNode list = root["paper"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlNode p = list.at(i);
    paper[p["env"].as_string() + "/" + p["planner"].as_string() + "/" + p["column"].as_string()] = p["value"].as_double();
  }
  return paper;
}

std::vector<std::string> unique_in_order(const std::vector<Group>& groups, bool env) {
  std::vector<std::string> out;
  for (const auto& g : groups) {
    const std::string& name = env ? g.env : g.planner;
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

const Group* find_group(const std::vector<Group>& groups, const std::string& env, const std::string& planner) {
  for (const auto& g : groups)
    if (g.env == env && g.planner == planner) return &g;
  return nullptr;
}

struct Metric {
  std::string name;    // column heading suffix
  std::string key;     // paper column key
  bool higher_is_better;
  std::function<Cell(const Group&)> compute;
};

Layout build_layout(const std::string& title, const std::vector<Group>& groups, const std::vector<Metric>& metrics,
                    const PaperValues& paper) {
  Layout l;
  l.title = title;
  const auto envs = unique_in_order(groups, true);
  l.envs = envs;
  bool cost_median = false;
  for (const auto& m : metrics) {
    l.metrics.push_back(m.name);
    cost_median = cost_median || m.key == "c_final_median" || m.key == "c_init_median";
  }
  if (cost_median)
    l.caption_note = "Median costs count an unsolved trial as +inf (-: fewer than half of the trials solved).";
  l.row_names = unique_in_order(groups, false);
  bool any_paper = false;
  for (const auto& env : envs)
    for (const auto& m : metrics) {
      l.column_names.push_back(env + " " + m.name);
      l.higher_is_better.push_back(m.higher_is_better);
    }
  for (const auto& planner : l.row_names) {
    std::vector<Cell> row;
    for (const auto& env : envs) {
      const Group* g = find_group(groups, env, planner);
      for (const auto& m : metrics) {
        Cell cell = g ? m.compute(*g) : Cell{NAN, "-", ""};
        const auto it = paper.find(env + "/" + planner + "/" + m.key);
        if (it != paper.end()) cell.paper = fixed(it->second, 4);
        any_paper = any_paper || it != paper.end();
        row.push_back(cell);
      }
    }
    l.cells.push_back(std::move(row));
  }
  if (any_paper) l.caption_note.append(l.caption_note.empty() ? "" : " ").append("In parentheses: the paper's value.");
  return l;
}

std::string general(double v) {
  if (std::isnan(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// Sec. IV-A's volume mismatch: one row per (beta, cost factor) of volume_mismatch.csv, every
// estimate with its Monte Carlo standard error, the paper's median mismatch beside ours. Nothing
// is bold: no column has a "best" value.
Layout volume_mismatch_layout(const CsvTable& t, const PaperValues& paper, const std::string& env) {
  Layout l;
  l.title = "Whitening volume mismatch (Sec. IV-A): Monte Carlo volumes (± standard error)";
  l.row_heading = "metric";
  l.column_names = {"c",        "vol(L^-T E)",        "closed form",         "vol(I_R)",     "vol(both)",
                    "mismatch %", "I_R missed by L^-T E %", "L^-T E outside I_R %", "sampler draws outside I_R %",
                    "vol(I_R): 2K - K segments", "admissible c'/c", "I_R missed by admissible set %"};
  l.higher_is_better.assign(l.column_names.size(), false);
  for (const auto& row : t.rows) {
    const auto v = [&](const std::string& name) { return field_number(row.at(t.require(name))); };
    const auto pm = [&](const std::string& value, const std::string& se, double scale) {
      return Cell{NAN, general(scale * v(value)) + " ± " + general(scale * v(se)), ""};
    };
    l.row_names.push_back("beta = " + row.at(t.require("beta")) + ", c = " + row.at(t.require("cost_factor")) + " d_R");
    std::vector<Cell> cells = {Cell{NAN, general(v("c")), ""},
                               pm("vol_whitened", "se_vol_whitened", 1.0),
                               Cell{NAN, general(v("vol_whitened_formula")), ""},
                               pm("vol_true", "se_vol_true", 1.0),
                               pm("vol_intersection", "se_vol_intersection", 1.0),
                               pm("mismatch", "se_mismatch", 100.0),
                               pm("missed_fraction", "se_missed_fraction", 100.0),
                               pm("outside_fraction", "se_outside_fraction", 100.0),
                               pm("sampler_outside_fraction", "se_sampler_outside_fraction", 100.0),
                               pm("refinement_change", "se_refinement_change", 1.0),
                               Cell{NAN, general(v("admissible_factor")), ""},
                               pm("admissible_missed_fraction", "se_admissible_missed_fraction", 100.0)};
    const auto it = paper.find(env + "/beta=" + row.at(t.require("beta")) + "/mismatch_median_pct");
    if (it != paper.end()) cells[5].paper = fixed(it->second, 1);
    l.cells.push_back(std::move(cells));
  }
  return l;
}

// The plots plot_results.py may draw, in the order the report shows them.
constexpr const char* kPlots[] = {"convergence", "tree", "carm_field", "frames", "scaling"};

// A `ritstar plan` directory of a robot scene (metadata.yaml names its source and path.csv
// exists): the path as frames of the collision-sphere model, and the scene's boxes and meshes, for
// the frames plot.
void write_robot_frames(const fs::path& dir) {
  if (!fs::exists(dir / "path.csv") || !fs::exists(dir / "metadata.yaml")) return;
  const YamlNode meta = YamlNode::load_file((dir / "metadata.yaml").string());
  if (!meta.has("source")) return;
  const auto env = load_environment(meta["source"].as_string(), {});
  if (!env->robot) return;
  constexpr int kFrames = 5;
  write_file_atomically((dir / "report" / "frames_spheres.csv").string(),
                        sphere_frames_csv(*env, read_path_csv((dir / "path.csv").string()), kFrames));
  std::string boxes = "lx,ly,lz,ux,uy,uz\n";
  for (const auto& box : env->boxes) {
    if (box.lower.size() != 3) continue;
    for (int i = 0; i < 6; ++i) boxes += (i ? "," : "") + format_number(i < 3 ? box.lower[i] : box.upper[i - 3]);
    boxes += "\n";
  }
  write_file_atomically((dir / "report" / "robot_boxes.csv").string(), boxes);
  write_file_atomically((dir / "report" / "robot_meshes.csv").string(), mesh_triangles_csv(*env));
}

}  // namespace

std::string write_report(const ReportOptions& options, std::ostream& log) {
  const fs::path dir(options.dir);
  if (fs::exists(dir / "volume_mismatch.csv") && fs::exists(dir / "campaign.yaml")) {
    const YamlNode campaign = YamlNode::load_file((dir / "campaign.yaml").string());
    const CsvTable t = read_csv_file((dir / "volume_mismatch.csv").string());
    if (t.rows.empty()) throw InputError(options.dir + "/volume_mismatch.csv", "has no rows");
    const Layout l = volume_mismatch_layout(t, read_paper(dir / "campaign.yaml"), campaign["environment"].as_string());
    const std::string note =
        "Volumes are Lebesgue measures in configuration space, within the bounds. \"mismatch\" is the paper's "
        "|vol(L^-T E) - vol(I_R)| / vol(I_R); in brackets the paper's median (for beta = 0 an upper bound, "
        "\"< 0.5 %\"). The last column is the change of vol(I_R) when the geodesics use twice as many segments "
        "(same draws): the discretisation error of d_R.\n\n";
    const std::string markdown = "# Report: " + options.dir + "\n\n" + render_markdown(l) + "\n" + note;
    fs::create_directories(dir / "report");
    write_file_atomically((dir / "report" / "report.md").string(), markdown);
    write_file_atomically((dir / "report" / "tables.tex").string(), render_latex(l));
    log << markdown << "report written to " << (dir / "report").string() << "\n";
    return markdown;
  }
  if (!fs::exists(dir / "trials.csv")) throw InputError(options.dir, "holds no trials.csv (run `ritstar bench --out DIR` first)");
  const CsvTable trials = read_csv_file((dir / "trials.csv").string());
  if (trials.rows.empty()) throw InputError(options.dir + "/trials.csv", "has no trials");
  const std::vector<Group> groups = group_rows(trials);
  const PaperValues paper = read_paper(dir / "campaign.yaml");
  std::string kind = "benchmark";
  if (fs::exists(dir / "campaign.yaml")) {
    const YamlNode root = YamlNode::load_file((dir / "campaign.yaml").string());
    if (root.has("report")) kind = root["report"].as_string();
  }

  const auto median_of = [&](const std::string& column, int digits) {
    return [&trials, column, digits](const Group& g) {
      const double v = median(values(g, trials, column));
      return Cell{v, fixed(v, digits), ""};
    };
  };
  // The median of a cost over every trial of the group, an unsolved one counting as +inf (the
  // convergence plot's median at the final time, plot_results.py): the middle value, for an even
  // count the mean of the two middle ones, their lower one when the upper is +inf (exactly half
  // solved); "-" when fewer than half of the trials are solved.
  const auto median_counting_unsolved_of = [&](const std::string& column, int digits) {
    return [&trials, column, digits](const Group& g) {
      const auto all = values(g, trials, column, false);
      const auto solved = values(g, trials, "success", false);
      std::vector<double> costs;
      for (std::size_t i = 0; i < all.size(); ++i) costs.push_back(solved[i] == 1.0 ? all[i] : INFINITY);
      std::sort(costs.begin(), costs.end());
      const std::size_t n = costs.size();
      double m = NAN;
      if (n % 2 == 1) {
        m = costs[n / 2];
      } else if (n > 0) {
        m = std::isinf(costs[n / 2]) ? costs[n / 2 - 1] : 0.5 * (costs[n / 2 - 1] + costs[n / 2]);
      }
      if (std::isinf(m)) m = NAN;
      return Cell{m, fixed(m, digits), ""};
    };
  };
  const auto min_of = [&](const std::string& column, int digits) {
    return [&trials, column, digits](const Group& g) {
      const auto v = values(g, trials, column);
      const double m = v.empty() ? NAN : *std::min_element(v.begin(), v.end());
      return Cell{m, fixed(m, digits), ""};
    };
  };
  const Metric success{"succ. %", "success", true, [&trials](const Group& g) {
                         const auto all = values(g, trials, "success", false);
                         const double s = 100.0 * mean(all);
                         return Cell{s, fixed(s, 0), ""};
                       }};
  const Metric mean_cost{"mean cost", "c_final_mean", false, [&trials](const Group& g) {
                           const auto v = values(g, trials, "c_final");
                           return Cell{mean(v), fixed(mean(v), 4) + " ± " + fixed(stddev(v), 4), ""};
                         }};

  std::vector<Layout> layouts;
  if (kind == "ablation") {
    layouts.push_back(build_layout("Ablation: mean final cost (± std) under the base metric", groups,
                                   {mean_cost, success}, paper));
  } else if (kind == "carm") {
    // Table VI reports means, the CARM analysis of Sec. V-E medians: both columns, so that each
    // config's paper numbers stand beside the statistic they are.
    layouts.push_back(build_layout(
        "CARM quality: final cost under the base metric (mean ± std, median)", groups,
        {mean_cost, {"c_fin med", "c_final_median", false, median_counting_unsolved_of("c_final", 4)}, success},
        paper));
  } else if (kind == "sweep") {
    layouts.push_back(build_layout(
        "Sweep: median final cost under the base metric", groups,
        {{"c_fin med", "c_final_median", false, median_counting_unsolved_of("c_final", 4)}, success}, paper));
  } else if (kind == "profile") {
    // The sum of `column` over every trial of the group as a share of the sum of `total`.
    const auto percent_of = [&trials](const std::string& column, const std::string& total) {
      return [&trials, column, total](const Group& g) {
        const auto part = values(g, trials, column, false);
        const auto all = values(g, trials, total, false);
        double a = 0, b = 0;
        for (double x : part) a += x;
        for (double x : all) b += x;
        return Cell{NAN, fixed(b > 0 ? 100.0 * a / b : NAN, 1) + "%", ""};
      };
    };
    const auto share = [&percent_of](const std::string& column) { return percent_of(column, "wall_s"); };
    const auto rate = [&percent_of](const std::string& column) { return percent_of(column, "edges_considered"); };
    layouts.push_back(build_layout("Runtime profile: share of wall time", groups,
                                   {{"collision", "", false, share("time_collision_s")},
                                    {"neighbours", "", false, share("time_neighbours_s")},
                                    {"metric", "", false, share("time_metric_s")},
                                    {"CARM", "", false, share("time_carm_s")}},
                                   paper));
    layouts.push_back(build_layout("Cascade: share of candidate edges", groups,
                                   {{"rejected L1", "", false, rate("rejected_l1")},
                                    // the part of L1 decided by the certified bounds (issue 13)
                                    {"L1 by bound", "", false, rate("rejected_by_bound")},
                                    {"rejected L2", "", false, rate("rejected_l2")},
                                    {"rejected L3 cost", "", false, rate("rejected_l3")},
                                    {"in collision", "", false, rate("rejected_collision")}},
                                   paper));
  } else if (kind == "scaling") {
    // Every result but the timings is identical across the thread variants (settings.bit.threads),
    // so the median wall times compare like for like; the speed-up plot is plots/scaling.
    layouts.push_back(build_layout("Scaling: median wall time per run (s) and median final cost", groups,
                                   {{"wall med", "wall_median", false,
                                     [&trials](const Group& g) {
                                       // Every run, solved or not: the time is what scales.
                                       const double v = median(values(g, trials, "wall_s", false));
                                       return Cell{v, fixed(v, 3), ""};
                                     }},
                                    {"c_fin med", "c_final_median", false, median_counting_unsolved_of("c_final", 4)},
                                    success},
                                   paper));
  } else {
    layouts.push_back(build_layout("Benchmark: min/median time to first solution (s), median initial and final cost",
                                   groups,
                                   {{"t_min", "t_init_min", false, min_of("t_init_s", 4)},
                                    {"t_med", "t_init_median", false, median_of("t_init_s", 4)},
                                    {"c_init med", "c_init_median", false, median_counting_unsolved_of("c_init", 4)},
                                    {"c_fin med", "c_final_median", false, median_counting_unsolved_of("c_final", 4)},
                                    success},
                                   paper));
  }

  std::string markdown = "# Report: " + options.dir + "\n\n";
  std::string latex;
  for (const auto& l : layouts) {
    markdown += render_markdown(l) + "\n";
    latex += render_latex(l) + "\n";
  }
  fs::create_directories(dir / "report");
  if (options.plots) {
    // Stale plots of an earlier report must not be linked again.
    for (const char* name : kPlots) {
      for (const char* extension : {".pdf", ".svg", ".png"})
        fs::remove(dir / "report" / (std::string(name) + extension));
    }
    fs::remove(dir / "report" / "convergence.csv");
    fs::remove(dir / "report" / "frames_spheres.csv");
    fs::remove(dir / "report" / "robot_boxes.csv");
    fs::remove(dir / "report" / "robot_meshes.csv");
    try {
      write_robot_frames(dir);
    } catch (const InputError& e) {
      // The tables do not depend on the scene file; a moved or edited one costs only this plot.
      log << "frames plot skipped: " << e.what() << "\n";
    }
    const std::string script = plot_script().string();
    const std::string command = options.python + " " + script + " " + dir.string() + " > " + (dir / "report" / "plot.log").string() + " 2>&1";
    const int status = std::system(command.c_str());
    if (status != 0) {
      log << "plots skipped: " << command << " failed (needs python3-matplotlib; see " << (dir / "report" / "plot.log").string() << ")\n";
    } else {
      log << "plots drawn by " << script << "\n";
      for (const char* name : kPlots)
        if (fs::exists(dir / "report" / (std::string(name) + ".svg")))
          markdown += "![" + std::string(name) + "](" + name + ".svg)\n";
    }
  }
  write_file_atomically((dir / "report" / "report.md").string(), markdown);
  write_file_atomically((dir / "report" / "tables.tex").string(), latex);
  log << markdown;
  log << "report written to " << (dir / "report").string() << "\n";
  return markdown;
}

}  // namespace ritstar
