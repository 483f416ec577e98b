#include "engine/eval/comparison.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "engine/eval/model_test.h"

namespace intentscope::eval {
namespace {

std::optional<double> Delta(std::optional<double> a, std::optional<double> b) {
  if (!a || !b) return std::nullopt;
  return *b - *a;
}

// Per-class and macro scores of a pooled matrix, as AblationRow has them:
// F1 only for true classes (SPEC §9), predictability for classes with samples.
void Score(const ConfusionMatrix& m, ComparisonSide& side) {
  side.confusion_counts = m.counts();
  side.class_f1.clear();
  side.class_predictability.clear();
  for (int c = 0; c < m.classes(); ++c) {
    side.class_f1.push_back(m.totals()[c] > 0 ? m.F1(c) : std::nullopt);
    side.class_predictability.push_back(m.Predictability(c));
  }
  side.f1 = m.MacroF1();
  side.predictability = m.MacroPredictability();
}

using SampleKey = std::tuple<std::string, Hand, int>;

}  // namespace

std::optional<double> ClassComparison::f1_delta() const { return Delta(f1_a, f1_b); }
std::optional<double> ClassComparison::predictability_delta() const {
  return Delta(predictability_a, predictability_b);
}

EvaluationOptions SideRunOptions(EvaluationOptions base, double window_s, intent::Scoring scoring) {
  base.feature_sets = {intent::FeatureSet::kAll};
  base.users_validation = true;
  base.hands_validation = false;
  base.window_sweep_s.clear();
  base.keep_samples = true;
  base.training.window_s = window_s;
  base.training.scoring = scoring;
  return base;
}

ComparisonSide SideFromReport(const Report& report, std::string name) {
  if (report.samples.empty())
    throw std::invalid_argument("a comparison needs the report's samples (EvaluationOptions::keep_samples)");
  const auto row = std::find_if(report.ablation().begin(), report.ablation().end(), [](const AblationRow& r) {
    return r.features == intent::FeatureSet::kAll && r.validation == "users";
  });
  if (row == report.ablation().end()) throw std::invalid_argument("the report has no all-features users run");
  ComparisonSide side;
  side.name = std::move(name);
  std::size_t folds = 0;
  for (const ClassScores& c : report.per_class) folds = std::max(folds, c.predictability_per_fold.size());
  side.subtitle = fmt::format("users CV ({} folds), all features, {} rule, Δt {:.2f} s", folds,
                              intent::ToString(report.scoring), report.window_s);
  side.class_labels = report.class_labels;
  side.class_colors = report.class_colors;
  side.confusion_counts = row->confusion_counts;
  side.class_f1 = row->class_f1;
  side.class_predictability = row->class_predictability;
  side.f1 = row->f1;
  side.predictability = row->predictability;
  side.trial_ids = report.trial_ids;
  side.samples = report.samples;
  return side;
}

ComparisonSide SideFromModel(const EvaluationData& data, const intent::IntentionModel& model, std::string name,
                             const std::atomic<bool>* cancel) {
  ModelTestOptions options;
  options.outcomes = true;
  options.cancel = cancel;
  RuleOutcomes outcomes = TestModel(data, model, Fold{}, options);
  const RuleOutcome& own = *outcomes[static_cast<std::size_t>(RuleIndex(model.scoring))];
  ComparisonSide side;
  side.name = std::move(name);
  side.subtitle = fmt::format("the model tested on every labeled segment, {} rule, Δt {:.2f} s",
                              intent::ToString(model.scoring), model.window_s);
  side.class_labels = ClassLabels(data, model.other_hand_as_place_target);
  side.class_colors = ClassColors(*data.study, side.class_labels);
  Score(own.confusion, side);
  for (const TrialFeatures& t : data.trials) side.trial_ids.push_back(t.trial->info.id);
  side.samples = SamplesOf(data, own.outcomes);
  return side;
}

Comparison Compare(ComparisonSide a, ComparisonSide b) {
  Comparison out;
  // Classes and trials: a's, then b's others — each side's index mapped in.
  std::map<std::string, int> class_index, trial_index;
  const auto add_classes = [&](const ComparisonSide& side, bool is_a) {
    std::vector<int> map;
    for (std::size_t c = 0; c < side.class_labels.size(); ++c) {
      auto [it, added] = class_index.emplace(side.class_labels[c], static_cast<int>(out.classes.size()));
      if (added) {
        ClassComparison cc;
        cc.label = side.class_labels[c];
        cc.color = c < side.class_colors.size() ? side.class_colors[c] : "";
        out.classes.push_back(cc);
      }
      ClassComparison& cc = out.classes[static_cast<std::size_t>(it->second)];
      const auto at = [&](const std::vector<std::optional<double>>& v) { return c < v.size() ? v[c] : std::nullopt; };
      (is_a ? cc.f1_a : cc.f1_b) = at(side.class_f1);
      (is_a ? cc.predictability_a : cc.predictability_b) = at(side.class_predictability);
      map.push_back(it->second);
    }
    return map;
  };
  const auto add_trials = [&](const ComparisonSide& side) {
    std::vector<int> map;
    for (const std::string& id : side.trial_ids) {
      auto [it, added] = trial_index.emplace(id, static_cast<int>(out.trial_ids.size()));
      if (added) out.trial_ids.push_back(id);
      map.push_back(it->second);
    }
    return map;
  };
  const std::vector<int> classes_a = add_classes(a, true), classes_b = add_classes(b, false);
  const std::vector<int> trials_a = add_trials(a), trials_b = add_trials(b);
  const auto cls = [](const std::vector<int>& map, int c) {
    return c >= 0 && static_cast<std::size_t>(c) < map.size() ? map[static_cast<std::size_t>(c)] : -1;
  };

  // Both sample lists are sorted by (trial, hand, frame) of their own trial
  // order; join them on (trial id, hand, frame).
  std::map<SampleKey, const SampleOutcome*> of_a;
  for (const SampleOutcome& s : a.samples)
    of_a.emplace(SampleKey{a.trial_ids.at(static_cast<std::size_t>(s.trial)), s.hand, s.frame}, &s);
  for (const SampleOutcome& sb : b.samples) {
    const auto it = of_a.find(SampleKey{b.trial_ids.at(static_cast<std::size_t>(sb.trial)), sb.hand, sb.frame});
    if (it == of_a.end()) continue;
    ++out.common_samples;
    const SampleOutcome& sa = *it->second;
    ChangedSample c;
    c.trial = trials_b[static_cast<std::size_t>(sb.trial)];
    c.hand = sb.hand;
    c.frame = sb.frame;
    c.time = sb.time;
    c.truth = cls(classes_b, sb.truth);
    c.predicted_a = cls(classes_a, sa.predicted);
    c.predicted_b = cls(classes_b, sb.predicted);
    c.score_a = sa.score;
    c.score_b = sb.score;
    if (c.predicted_a == c.predicted_b) continue;
    out.fixed += c.fixed();
    out.broken += c.broken();
    out.changed.push_back(c);
  }
  std::sort(out.changed.begin(), out.changed.end(), [](const ChangedSample& x, const ChangedSample& y) {
    return std::tie(x.trial, x.hand, x.frame) < std::tie(y.trial, y.hand, y.frame);
  });
  out.a = std::move(a);
  out.b = std::move(b);
  return out;
}

namespace {

Heatmap SideConfusion(const ComparisonSide& side, const std::string& which) {
  Heatmap m;
  m.title = fmt::format("Confusion matrix {}: {}", which, side.name);
  m.subtitle = side.subtitle + "; rows normalized";
  m.colorbar_title = "share of the true class [%]";
  m.col_labels = side.class_labels;
  m.col_colors = side.class_colors;
  std::vector<Eigen::Index> rows;
  for (std::size_t c = 0; c < side.class_predictability.size(); ++c)
    if (side.class_predictability[c]) rows.push_back(static_cast<Eigen::Index>(c));
  m.values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), side.confusion_counts.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double sum = side.confusion_counts.row(rows[i]).sum();
    if (sum > 0) m.values.row(static_cast<Eigen::Index>(i)) = side.confusion_counts.row(rows[i]) / sum;
    m.row_labels.push_back(side.class_labels[static_cast<std::size_t>(rows[i])]);
    m.row_colors.push_back(static_cast<std::size_t>(rows[i]) < side.class_colors.size()
                               ? side.class_colors[static_cast<std::size_t>(rows[i])]
                               : "");
  }
  return m;
}

BarChart PerClassBars(const Comparison& c, bool f1) {
  BarChart b;
  b.title = f1 ? "F1 per class: A and B" : "Predictability per class: A and B";
  b.subtitle = fmt::format("A: {}; B: {}", c.a.name, c.b.name);
  b.x_label = "class (target object)";
  b.y_label = f1 ? "F1 [%]" : "predictability [%]";
  b.y_min = 0;
  b.y_max = 100;
  b.series = {{"A: " + c.a.name, PaletteColor(2), {}}, {"B: " + c.b.name, PaletteColor(0), {}}};
  for (const ClassComparison& k : c.classes) {
    // A class without true samples on either side has nothing to show.
    if (!k.predictability_a && !k.predictability_b) continue;
    const auto pct = [](std::optional<double> v) { return v ? 100 * *v : NAN; };
    b.categories.push_back({k.label, ""});
    b.series[0].values.push_back(pct(f1 ? k.f1_a : k.predictability_a));
    b.series[1].values.push_back(pct(f1 ? k.f1_b : k.predictability_b));
  }
  return b;
}

}  // namespace

std::vector<NamedChart> ComparisonCharts(const Comparison& c) {
  FigureStyle one_column;
  FigureStyle two_columns;
  two_columns.width_in = kTwoColumnIn;
  return {{"compare_f1", PerClassBars(c, true), two_columns},
          {"compare_predictability", PerClassBars(c, false), two_columns},
          {"compare_confusion_a", SideConfusion(c.a, "A"), one_column},
          {"compare_confusion_b", SideConfusion(c.b, "B"), one_column}};
}

}  // namespace intentscope::eval
