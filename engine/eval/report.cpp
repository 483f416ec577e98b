#include "engine/eval/report.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/version.h"
#include "engine/eval/svg_figure.h"

namespace intentscope::eval {
namespace {

using nlohmann::json;
using intent::FeatureSet;

// The paper's Table I (real data), for reference only (SPEC §9).
struct PaperRow {
  FeatureSet set;
  double f1_users, f1_hands, pred_users, pred_hands;
};
constexpr PaperRow kPaper[] = {{FeatureSet::kAll, 0.82, 0.80, 0.71, 0.73},
                               {FeatureSet::kAoiGs, 0.80, 0.81, 0.71, 0.73},
                               {FeatureSet::kTpaGs, 0.38, 0.45, 0.71, 0.73},
                               {FeatureSet::kAoiTpa, 0.48, 0.50, 0.99, 0.99}};

// null where a value does not exist (never NaN).
json OptionalsToJson(const std::vector<std::optional<double>>& values) {
  json out = json::array();
  for (const auto& v : values) out.push_back(v ? json(*v) : json(nullptr));
  return out;
}

json MatrixToJson(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

const AblationRow* Find(const std::vector<AblationRow>& rows, FeatureSet set, const std::string& validation) {
  for (const AblationRow& row : rows)
    if (row.features == set && row.validation == validation) return &row;
  return nullptr;
}

json AblationToJson(const std::vector<AblationRow>& rows) {
  json ablation = json::array();
  for (const AblationRow& row : rows)
    ablation.push_back({{"features", std::string(intent::ToString(row.features))},
                        {"validation", row.validation},
                        {"f1", row.f1},
                        {"predictability", row.predictability},
                        {"pick_place_confusions", row.pick_place_confusions},
                        {"class_f1", OptionalsToJson(row.class_f1)},
                        {"class_predictability", OptionalsToJson(row.class_predictability)},
                        {"confusion_counts", MatrixToJson(row.confusion_counts)}});
  return ablation;
}

json BaselineToJson(const BaselineComparison& b) {
  return {{"f1", b.f1},
          {"predictability", b.predictability},
          {"matched",
           {{"threshold", b.matched.threshold},
            {"f1", b.matched.f1},
            {"predictability", b.matched.predictability},
            {"reached", b.matched.reached}}}};
}

const char* const kValidations[] = {"users", "hands"};

json EarlinessToJson(const std::vector<EarlinessPoint>& points) {
  json out = json::array();
  for (const EarlinessPoint& p : points)
    out.push_back({{"offset_s", p.offset_s},
                   {"samples", p.samples},
                   {"accuracy", p.accuracy},
                   {"predictability", p.predictability}});
  return out;
}

std::string Percent(double v) { return fmt::format("{:.0f}%", 100 * v); }

// --- Figures (docs/REPORT.md "Figures") -------------------------------------
// Fractions are drawn in percent; each figure's subtitle says what it was
// computed on. Pick classes (cylinders) and place classes (coasters) keep one
// colour each across figures.

constexpr const char* kPickColor = "#0072b2";            // PaletteColor(0)
constexpr const char* kPlaceColor = "#e69f00";           // PaletteColor(1)
constexpr const char* kScoreColor = "#0072b2";           // F1, accuracy
constexpr const char* kPredictabilityColor = "#d55e00";  // PaletteColor(3)

std::string FeatureSetName(FeatureSet set) {
  switch (set) {
    case FeatureSet::kAll:
      return "all features";
    case FeatureSet::kAoiGs:
      return "AOI + GS";
    case FeatureSet::kTpaGs:
      return "TPA + GS";
    case FeatureSet::kAoiTpa:
      return "AOI + TPA";
  }
  return std::string(intent::ToString(set));
}

std::size_t UserFolds(const Report& r) {
  std::size_t folds = 0;
  for (const ClassScores& c : r.per_class) folds = std::max(folds, c.predictability_per_fold.size());
  return folds;
}

// "users CV (5 folds), all features, likelihood-ratio rule"
std::string MainRowSubtitle(const Report& r) {
  return fmt::format("users CV ({} folds), all features, {} rule", UserFolds(r), intent::ToString(r.scoring));
}

double Pct(double fraction) { return 100 * fraction; }

LineChart EarlinessChart(const Report& r, const std::vector<EarlinessPoint>& points, const std::string& phase) {
  LineChart c;
  c.title = fmt::format("Earliness: {} segments", phase);
  c.subtitle = MainRowSubtitle(r);
  c.x_label = "time relative to the segment end [s]";
  c.y_label = "accuracy, predictability [%]";
  c.x_min = -0.9;
  c.x_max = 0.0;
  c.y_min = 0;
  c.y_max = 100;
  Series acc{"accuracy (of predicted samples)", {}, {}, kScoreColor, false, Marker::kCircle};
  Series pred{"predictability", {}, {}, kPredictabilityColor, true, Marker::kSquare};
  for (const EarlinessPoint& p : points) {
    acc.x.push_back(p.offset_s);
    acc.y.push_back(p.samples > 0 && p.predictability > 0 ? Pct(p.accuracy) : NAN);
    pred.x.push_back(p.offset_s);
    pred.y.push_back(p.samples > 0 ? Pct(p.predictability) : NAN);
  }
  c.series = {acc, pred};
  return c;
}

BoxPlot PerClassPlot(const Report& r, bool f1) {
  BoxPlot b;
  b.title = f1 ? "F1 per class" : "Predictability per class";
  b.subtitle = MainRowSubtitle(r);
  b.x_label = "class (target object)";
  b.y_label = f1 ? "F1 [%]" : "predictability [%]";
  b.y_min = 0;
  b.y_max = 100;
  b.legend = {{"cylinder (pick)", kPickColor}, {"coaster (place)", kPlaceColor}};
  b.value_label = "one fold";
  for (const ClassScores& cs : r.per_class) {
    if (cs.predictability_per_fold.empty()) continue;  // never a true class
    std::vector<double> values = f1 ? cs.f1_per_fold : cs.predictability_per_fold;
    for (double& v : values) v = Pct(v);
    b.groups.push_back({cs.label, values, cs.label.rfind('a', 0) == 0 ? kPickColor : kPlaceColor});
  }
  return b;
}

Heatmap ConfusionMap(const Report& r) {
  Heatmap m;
  m.title = "Confusion matrix";
  m.subtitle = MainRowSubtitle(r) + "; rows normalized";
  m.colorbar_title = "share of the true class [%]";
  m.col_labels = r.class_labels;
  m.col_colors = r.class_colors;
  // Rows only for classes that occur as the truth ("other hand" never does).
  const std::vector<int> true_rows = ConfusionRows(r);
  m.values = Eigen::MatrixXd(static_cast<Eigen::Index>(true_rows.size()), r.confusion.cols());
  for (std::size_t i = 0; i < true_rows.size(); ++i) {
    m.values.row(static_cast<Eigen::Index>(i)) = r.confusion.row(true_rows[i]);
    m.row_labels.push_back(r.class_labels[static_cast<std::size_t>(true_rows[i])]);
    if (static_cast<std::size_t>(true_rows[i]) < r.class_colors.size())
      m.row_colors.push_back(r.class_colors[static_cast<std::size_t>(true_rows[i])]);
  }
  return m;
}

LineChart WindowChart(const Report& r) {
  LineChart c;
  c.title = "F1 and predictability vs window size";
  c.subtitle = MainRowSubtitle(r);
  c.x_label = "window Δt [s]";
  c.y_label = "F1, predictability [%]";
  c.x_min = 0;
  c.x_max = 1.25;
  c.y_min = 0;
  c.y_max = 100;
  c.vertical_lines = {{r.window_s, fmt::format("model's Δt = {:.2f} s", r.window_s)}};
  Series f1{"F1", {}, {}, kScoreColor, false, Marker::kCircle};
  Series pred{"predictability", {}, {}, kPredictabilityColor, true, Marker::kSquare};
  for (const WindowPoint& w : r.window_sweep) {
    f1.x.push_back(w.window_s);
    f1.y.push_back(Pct(w.f1));
    pred.x.push_back(w.window_s);
    pred.y.push_back(Pct(w.predictability));
  }
  c.series = {f1, pred};
  return c;
}

// Table I as bars: per feature set and validation, both rules beside the
// paper's figure, and the fixation baseline (no training, every segment).
BarChart AblationChart(const Report& r, bool f1) {
  using intent::Scoring;
  const RuleResults& plain = r.rules[RuleIndex(Scoring::kLikelihood)];
  const RuleResults& ratio = r.rules[RuleIndex(Scoring::kLikelihoodRatio)];
  BarChart b;
  b.title =
      f1 ? "Ablation: F1 per feature set and validation" : "Ablation: predictability per feature set and validation";
  b.subtitle = fmt::format(
      "both scoring rules from the same models, beside the paper's Table I (its real VR data); users: {}-fold CV "
      "across participants, hands: trained on one hand, tested on the other",
      UserFolds(r));
  b.x_label = "feature set and validation";
  b.y_label = f1 ? "F1 [%]" : "predictability [%]";
  b.y_min = 0;
  b.y_max = 100;
  b.series = {{"likelihood (the paper's rule)", PaletteColor(2), {}},
              {"likelihood-ratio", PaletteColor(0), {}},
              {"paper, Table I", "#ffffff", {}},
              {"fixation baseline (no HMM)", PaletteColor(1), {}}};
  const auto value = [&](const RuleResults& rule, FeatureSet set, const std::string& validation) {
    const AblationRow* row = Find(rule.ablation, set, validation);
    return row ? Pct(f1 ? row->f1 : row->predictability) : NAN;
  };
  for (const PaperRow& p : kPaper) {
    for (const std::string validation : kValidations) {
      const bool users = validation == "users";
      b.categories.push_back({validation, FeatureSetName(p.set)});
      b.series[0].values.push_back(value(plain, p.set, validation));
      b.series[1].values.push_back(value(ratio, p.set, validation));
      b.series[2].values.push_back(Pct(f1 ? (users ? p.f1_users : p.f1_hands) : (users ? p.pred_users : p.pred_hands)));
      b.series[3].values.push_back(NAN);
    }
  }
  b.categories.push_back({"", "fixation baseline"});
  for (int s = 0; s < 3; ++s) b.series[static_cast<std::size_t>(s)].values.push_back(NAN);
  b.series[3].values.push_back(Pct(f1 ? r.baseline().f1 : r.baseline().predictability));
  return b;
}

}  // namespace

json ReportToJson(const Report& r) {
  json ablation = AblationToJson(r.ablation());
  json rules = json::object();
  for (const RuleResults& rule : r.rules)
    rules[std::string(intent::ToString(rule.scoring))] = {{"ablation", AblationToJson(rule.ablation)},
                                                          {"baseline", BaselineToJson(rule.baseline)}};
  json per_class = json::array();
  for (const ClassScores& c : r.per_class)
    per_class.push_back(
        {{"class", c.label}, {"f1_per_fold", c.f1_per_fold}, {"predictability_per_fold", c.predictability_per_fold}});
  json sweep = json::array();
  for (const WindowPoint& w : r.window_sweep)
    sweep.push_back({{"window_s", w.window_s}, {"f1", w.f1}, {"predictability", w.predictability}});
  json findings = json::array();
  for (const Finding& f : CheckFindings(r))
    findings.push_back({{"rule", std::string(intent::ToString(f.rule))},
                        {"claim", f.claim},
                        {"holds", f.holds},
                        {"detail", f.detail}});
  return {{"study", r.study},
          {"engine_version", std::string(EngineVersion())},
          {"participants", r.participants},
          {"trials", r.trials},
          {"segments", r.segments},
          {"seed", r.seed},
          {"window_s", r.window_s},
          {"threshold", r.threshold},
          {"scoring", std::string(intent::ToString(r.scoring))},
          {"aoi_shapes", std::string(gaze::ToString(r.aoi_shapes))},
          {"seconds", r.seconds},
          {"classes", r.class_labels},
          {"class_colors", r.class_colors},
          {"ablation", ablation},
          {"baseline", BaselineToJson(r.baseline())},
          {"rules", rules},
          {"per_class", per_class},
          {"confusion", {{"counts", MatrixToJson(r.confusion_counts)}, {"normalized", MatrixToJson(r.confusion)}}},
          {"window_sweep", sweep},
          {"earliness", {{"pick", EarlinessToJson(r.earliness_pick)}, {"place", EarlinessToJson(r.earliness_place)}}},
          {"handover",
           {{"trials", r.handover.trials},
            {"detected", r.handover.detected},
            {"rate", r.handover.rate},
            {"median_lead_s", r.handover.median_lead_s},
            {"lead_s", r.handover.lead_s}}},
          {"findings", findings}};
}

std::vector<Finding> CheckFindings(const Report& r) {
  using intent::Scoring;
  std::vector<Finding> out;
  const RuleResults& plain = r.rules[RuleIndex(Scoring::kLikelihood)];
  const RuleResults& ratio = r.rules[RuleIndex(Scoring::kLikelihoodRatio)];
  const auto f1 = [](const RuleResults& rule, FeatureSet s, const std::string& validation) {
    const AblationRow* row = Find(rule.ablation, s, validation);
    return row ? row->f1 : 0.0;
  };
  for (const std::string validation : kValidations) {
    const double all = f1(plain, FeatureSet::kAll, validation), aoi = f1(plain, FeatureSet::kAoiGs, validation),
                 tpa = f1(plain, FeatureSet::kTpaGs, validation);
    out.push_back({Scoring::kLikelihood, fmt::format("F1(all) >= F1(aoi+gs) - 0.02 ({})", validation),
                   all >= aoi - 0.02, fmt::format("{:.3f} vs {:.3f}", all, aoi)});
    out.push_back({Scoring::kLikelihood, fmt::format("F1(aoi+gs) - F1(tpa+gs) >= 0.2 ({})", validation),
                   aoi - tpa >= 0.2, fmt::format("{:.3f} - {:.3f} = {:.3f}", aoi, tpa, aoi - tpa)});
    const AblationRow* best = nullptr;
    for (const AblationRow& row : plain.ablation)
      if (row.validation == validation && (!best || row.predictability > best->predictability)) best = &row;
    out.push_back({Scoring::kLikelihood, fmt::format("aoi+tpa has the highest predictability ({})", validation),
                   best && best->features == FeatureSet::kAoiTpa,
                   best ? fmt::format("highest: {} ({:.3f})", intent::ToString(best->features), best->predictability)
                        : "no rows"});
    int confusions = 0;
    for (const AblationRow& row : plain.ablation)
      if (row.validation == validation && row.features != FeatureSet::kAoiTpa) confusions += row.pick_place_confusions;
    out.push_back({Scoring::kLikelihood,
                   fmt::format("pick and place are never confused when GS is in the feature set ({})", validation),
                   confusions == 0, fmt::format("{} confused samples over the GS feature sets", confusions)});
  }
  for (const std::string validation : kValidations) {
    const double all = f1(ratio, FeatureSet::kAll, validation), plain_all = f1(plain, FeatureSet::kAll, validation);
    out.push_back({Scoring::kLikelihoodRatio,
                   fmt::format("F1(all) above the likelihood rule's F1(all) ({})", validation), all > plain_all,
                   fmt::format("{:.3f} vs {:.3f}", all, plain_all)});
  }
  const BaselineComparison& b = ratio.baseline;
  const AblationRow* main_row = Find(ratio.ablation, FeatureSet::kAll, "users");
  const std::string own = main_row ? fmt::format("; at its own threshold F1 {:.3f}, predictability {:.3f}",
                                                 main_row->f1, main_row->predictability)
                                   : std::string();
  out.push_back(
      {Scoring::kLikelihoodRatio, "the GHMM beats the fixation baseline at the baseline's predictability (users)",
       b.matched.reached && b.matched.f1 > b.f1,
       b.matched.reached
           ? fmt::format("F1 {:.3f} vs {:.3f} at predictability {:.3f} vs {:.3f} (threshold raised to {:.4g}){}",
                         b.matched.f1, b.f1, b.matched.predictability, b.predictability, b.matched.threshold, own)
           : fmt::format("the GHMM's predictability {:.3f} is already below the baseline's {:.3f}{}",
                         b.matched.predictability, b.predictability, own)});
  return out;
}

namespace {

// F1 and predictability of every class in every ablation row (folds
// pooled), classes without true samples left out.
std::string PerClassTables(const Report& r) {
  std::vector<std::size_t> shown;
  for (std::size_t c = 0; c < r.class_labels.size(); ++c)
    for (const AblationRow& row : r.ablation())
      if (c < row.class_predictability.size() && row.class_predictability[c]) {
        shown.push_back(c);
        break;
      }
  if (shown.empty()) return {};
  std::string header = "| features | validation |", rule = "|---|---|";
  for (std::size_t c : shown) {
    header += fmt::format(" {} |", r.class_labels[c]);
    rule += "---|";
  }
  const auto cell = [](const std::vector<std::optional<double>>& v, std::size_t c) {
    return c < v.size() && v[c] ? fmt::format("{:.2f}", *v[c]) : std::string("–");
  };
  std::string md = "## Per class (folds pooled)\n\n";
  for (const bool f1 : {true, false}) {
    md += f1 ? "F1:\n\n" : "Predictability:\n\n";
    md += fmt::format("{}\n{}\n", header, rule);
    for (const AblationRow& row : r.ablation()) {
      md += fmt::format("| {} | {} |", intent::ToString(row.features), row.validation);
      for (std::size_t c : shown) md += fmt::format(" {} |", cell(f1 ? row.class_f1 : row.class_predictability, c));
      md += '\n';
    }
    md += "\n";
  }
  return md;
}

}  // namespace

std::string ReportToMarkdown(const Report& r) {
  std::string md = fmt::format(
      "# Intention estimation report: {}\n\n"
      "{} participants, {} trials, {} labeled segments; window {:.2f} s, threshold {}, {} scoring; AOI shapes: {}; "
      "fold seed {}; engine {}; computed in {:.1f} s.\n\n",
      r.study, r.participants, r.trials, r.segments, r.window_s, r.threshold, intent::ToString(r.scoring),
      gaze::ToString(r.aoi_shapes), r.seed, EngineVersion(), r.seconds);
  using intent::Scoring;
  const RuleResults& plain = r.rules[RuleIndex(Scoring::kLikelihood)];
  const RuleResults& ratio = r.rules[RuleIndex(Scoring::kLikelihoodRatio)];
  md +=
      "## Ablation: both scoring rules beside the paper's Table I\n\n"
      "The same trained models decided by the paper's plain log-likelihood (`likelihood`, the rule the "
      "paper's findings are checked under) and by the likelihood ratio against the not-the-target models "
      "(`likelihood-ratio`, the default estimator). F1 is macro-averaged over predicted samples only; "
      "predictability is the mean over classes of the share of samples with a prediction (SPEC §9). Paper "
      "figures are from its real VR data, for reference: the simulated study should reproduce their "
      "ordering, not their digits.\n\n"
      "| features | validation | F1 likelihood | F1 ratio | F1 (paper) | predictability likelihood | "
      "predictability ratio | predictability (paper) | pick↔place confusions (likelihood / ratio) |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const PaperRow& p : kPaper) {
    for (const std::string validation : kValidations) {
      const AblationRow* l = Find(plain.ablation, p.set, validation);
      const AblationRow* q = Find(ratio.ablation, p.set, validation);
      if (!l || !q) continue;
      const bool users = validation == "users";
      md +=
          fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} / {} |\n", intent::ToString(p.set), validation,
                      Percent(l->f1), Percent(q->f1), Percent(users ? p.f1_users : p.f1_hands),
                      Percent(l->predictability), Percent(q->predictability),
                      Percent(users ? p.pred_users : p.pred_hands), l->pick_place_confusions, q->pick_place_confusions);
    }
  }
  const BaselineComparison& base = r.baseline();
  md += fmt::format(
      "\n## Fixation baseline\n\nThe winning AOI in the window, no HMM (Fuchs 2021): F1 {}, "
      "predictability {}. F1 counts predicted samples only, so the GHMM (all features, users CV) is "
      "also compared at the baseline's predictability, its decision threshold raised until its "
      "predictability falls to the baseline's:\n\n"
      "| rule | GHMM F1 / predictability at its threshold | threshold raised to | GHMM F1 / "
      "predictability there | baseline F1 / predictability |\n|---|---|---|---|---|\n",
      Percent(base.f1), Percent(base.predictability));
  for (const RuleResults& rule : r.rules) {
    const AblationRow* row = Find(rule.ablation, FeatureSet::kAll, "users");
    const CurvePoint& m = rule.baseline.matched;
    md += fmt::format("| {} | {} / {} | {} | {} / {} | {} / {} |\n", intent::ToString(rule.scoring),
                      row ? Percent(row->f1) : "–", row ? Percent(row->predictability) : "–",
                      m.reached ? fmt::format("{:.4g}", m.threshold) : "not raised (already below)", Percent(m.f1),
                      Percent(m.predictability), Percent(rule.baseline.f1), Percent(rule.baseline.predictability));
  }
  md += fmt::format("\nThe rest of this report is the `{}` rule's.\n\n", intent::ToString(r.scoring));
  md += PerClassTables(r);
  md += "## The paper's findings on this study\n\n";
  for (const RuleResults& rule : r.rules) {
    md += fmt::format("Under `{}`:\n\n", intent::ToString(rule.scoring));
    for (const Finding& f : CheckFindings(r))
      if (f.rule == rule.scoring) md += fmt::format("- {} **{}** — {}\n", f.holds ? "✔" : "✘", f.claim, f.detail);
    md += "\n";
  }
  md += fmt::format(
      "## Hand-over detection\n\n{} of {} hand-over trials detected ({}) before the transfer; "
      "median lead {:.2f} s.\n",
      r.handover.detected, r.handover.trials, Percent(r.handover.rate), r.handover.median_lead_s);
  md += "\n## Figures\n\n";
  for (const Figure& f : ReportFigures(r)) md += fmt::format("![{0}]({0}.svg)\n", f.name);
  return md;
}

std::vector<NamedChart> ReportCharts(const Report& r) {
  FigureStyle one_column;  // IEEE 3.5 in
  FigureStyle two_columns;
  two_columns.width_in = kTwoColumnIn;
  return {{"per_class_f1", PerClassPlot(r, true), one_column},
          {"per_class_predictability", PerClassPlot(r, false), one_column},
          {"confusion_matrix", ConfusionMap(r), one_column},
          {"window_size", WindowChart(r), one_column},
          {"earliness_pick", EarlinessChart(r, r.earliness_pick, "pick"), one_column},
          {"earliness_place", EarlinessChart(r, r.earliness_place, "place"), one_column},
          {"ablation_f1", AblationChart(r, true), two_columns},
          {"ablation_predictability", AblationChart(r, false), two_columns}};
}

std::vector<Figure> ReportFigures(const Report& r) {
  std::vector<Figure> figures;
  for (const NamedChart& c : ReportCharts(r)) figures.push_back({c.name, RenderSvg(c.chart, c.style)});
  return figures;
}

std::vector<std::filesystem::path> WriteReport(const Report& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> written;
  auto write = [&](const std::string& name, const std::string& text) {
    WriteFileAtomically(dir / name, text);
    written.push_back(dir / name);
  };
  write("report.json", ReportToJson(r).dump(1) + "\n");
  write("report.md", ReportToMarkdown(r));
  for (const Figure& f : ReportFigures(r)) write(f.name + ".svg", f.svg);
  return written;
}

}  // namespace intentscope::eval
