#include "stratagem/learning/segmenter.h"
#include "stratagem/core/file_output.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "rest_stretch.h"
#include "stratagem/core/error.h"

namespace stratagem::learning {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "stratagem.segmenter/1";

/// Standardised features with a trailing column of ones, labels and sample weights.
struct TrainingSet {
  Eigen::MatrixXd z;
  Eigen::VectorXd y;
  Eigen::VectorXd w;
};

void checkTrainingOptions(const SegmenterTrainingOptions& options) {
  keyframeFeatureNames(options.features);  // checks the feature options
  if (!(options.label_margin_seconds >= 0) || !(options.l2 >= 0) || options.max_iterations < 1 ||
      !(options.tolerance > 0))
    throw UsageError("trainSegmenter: margin and l2 must be >= 0, iterations and tolerance > 0");
}

/// The features of every demonstration stacked, and the labels: 1 within the margin of a
/// true keyframe.
void stackFeatures(const std::vector<Demonstration>& demos, const SegmenterTrainingOptions& options,
                   Eigen::MatrixXd& x, Eigen::VectorXd& y) {
  std::vector<KeyframeFeatures> all;
  Eigen::Index rows = 0;
  for (const Demonstration& demo : demos) {
    if (!demo.keyframes)
      throw UsageError("trainSegmenter: demonstration '" + demo.name + "' has no keyframes");
    all.push_back(keyframeFeatures(demo, options.features));
    rows += all.back().values.rows();
  }
  x.resize(rows, all.front().values.cols());
  y.resize(rows);
  Eigen::Index row = 0;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    x.middleRows(row, all[d].values.rows()) = all[d].values;
    for (const double t : all[d].times) {
      const auto near = [&](double k) { return std::abs(t - k) <= options.label_margin_seconds; };
      y[row++] = std::any_of(demos[d].keyframes->begin(), demos[d].keyframes->end(), near);
    }
  }
}

/// Sets the model's mean and scale from `x` and returns `x` standardised, with a column of ones.
Eigen::MatrixXd standardise(const Eigen::MatrixXd& x, SegmenterModel& model) {
  model.mean = x.colwise().mean().transpose();
  const Eigen::MatrixXd centred = x.rowwise() - model.mean.transpose();
  model.scale = (centred.colwise().squaredNorm() / static_cast<double>(x.rows())).cwiseSqrt();
  for (double& s : model.scale) s = s > 1e-12 ? s : 1.0;
  Eigen::MatrixXd z(x.rows(), x.cols() + 1);
  z.leftCols(x.cols()) = centred.array().rowwise() / model.scale.transpose().array();
  z.col(x.cols()).setOnes();
  return z;
}

/// Weights that give each class half of the total weight 1.
Eigen::VectorXd balancedWeights(const Eigen::VectorXd& y) {
  const double positives = y.sum();
  const double negatives = static_cast<double>(y.size()) - positives;
  if (positives == 0 || negatives == 0)
    throw UsageError("trainSegmenter: the labels need both keyframe and other time points");
  return y.unaryExpr([&](double l) { return l > 0.5 ? 0.5 / positives : 0.5 / negatives; });
}

double sigmoid(double s) { return 1.0 / (1.0 + std::exp(-s)); }

/// log(1 + exp(s)) without overflow.
double softplus(double s) { return s > 0 ? s + std::log1p(std::exp(-s)) : std::log1p(std::exp(s)); }

/// The weighted log loss plus the L2 term (not on the trailing bias).
double objective(const TrainingSet& set, const Eigen::VectorXd& theta, double l2) {
  const Eigen::VectorXd s = set.z * theta;
  double loss = 0.0;
  for (Eigen::Index i = 0; i < s.size(); ++i) loss += set.w[i] * (softplus(s[i]) - set.y[i] * s[i]);
  return loss + 0.5 * l2 * theta.head(theta.size() - 1).squaredNorm();
}

/// The Newton direction at `theta` (to be subtracted).
Eigen::VectorXd newtonStep(const TrainingSet& set, const Eigen::VectorXd& theta, double l2) {
  const Eigen::VectorXd p = (set.z * theta).unaryExpr(&sigmoid);
  Eigen::VectorXd ridge = Eigen::VectorXd::Constant(theta.size(), l2 + 1e-10);
  ridge[theta.size() - 1] = 1e-10;
  Eigen::VectorXd gradient = set.z.transpose() * set.w.cwiseProduct(p - set.y);
  gradient.head(theta.size() - 1) += l2 * theta.head(theta.size() - 1);
  const Eigen::VectorXd curvature = (set.w.array() * p.array() * (1.0 - p.array())).matrix();
  Eigen::MatrixXd hessian = set.z.transpose() * curvature.asDiagonal() * set.z;
  hessian.diagonal() += ridge;
  return hessian.ldlt().solve(gradient);
}

/// Newton's method with step halving from zero weights.
Eigen::VectorXd minimise(const TrainingSet& set, const SegmenterTrainingOptions& options) {
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(set.z.cols());
  double value = objective(set, theta, options.l2);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    const Eigen::VectorXd step = newtonStep(set, theta, options.l2);
    double fraction = 1.0;
    while (fraction > 1e-10 && objective(set, theta - fraction * step, options.l2) > value)
      fraction /= 2;
    theta -= fraction * step;
    value = objective(set, theta, options.l2);
    if ((fraction * step).cwiseAbs().maxCoeff() < options.tolerance) break;
  }
  return theta;
}

void checkModel(const SegmenterModel& model) {
  const auto n = static_cast<Eigen::Index>(model.feature_names.size());
  if (model.feature_names != keyframeFeatureNames(model.features) || model.mean.size() != n ||
      model.scale.size() != n || model.weights.size() != n || !(model.scale.array() > 0).all())
    throw UsageError("segmenter model: names, mean, scale and weights do not fit its features");
}

/// The sample of p[first..last] with the largest value; of several equal ones, the one nearest
/// the middle time between the first and the last of them.
std::size_t strongestSample(const std::vector<double>& p, const std::vector<double>& times,
                            std::size_t first, std::size_t last) {
  const double top = *std::max_element(p.begin() + static_cast<std::ptrdiff_t>(first),
                                       p.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  std::vector<std::size_t> tied;
  for (std::size_t j = first; j <= last; ++j)
    if (p[j] == top) tied.push_back(j);
  const double middle = (times[tied.front()] + times[tied.back()]) / 2;
  return *std::min_element(tied.begin(), tied.end(), [&](std::size_t x, std::size_t y) {
    return std::abs(times[x] - middle) < std::abs(times[y] - middle);
  });
}

// --- JSON ---------------------------------------------------------------------------------

[[noreturn]] void fail(const std::string& file, const std::string& problem, const std::string& key,
                       const std::string& value = {}) {
  throw InputError(SourceLocation{file, 0, 0}, problem, key, value);
}

/// Throws for a member of `object` that is not one of `known`.
void refuseUnknown(const Json& object, const std::vector<std::string>& known,
                   const std::string& path, const std::string& file) {
  for (const auto& [key, value] : object.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      fail(file, "unknown key", path + key);
}

const Json& member(const Json& object, const std::string& name, const std::string& path,
                   const std::string& file) {
  const auto it = object.find(name);
  if (it == object.end()) fail(file, "missing key", path + name);
  return *it;
}

double number(const Json& object, const std::string& name, const std::string& path,
              const std::string& file) {
  const Json& value = member(object, name, path, file);
  if (!value.is_number() || !std::isfinite(value.get<double>()))
    fail(file, "expected a finite number", path + name, value.dump());
  return value.get<double>();
}

Eigen::VectorXd numbers(const Json& root, const std::string& name, std::size_t size,
                        const std::string& file) {
  const Json& array = member(root, name, "", file);
  if (!array.is_array() || array.size() != size)
    fail(file, "expected an array of " + std::to_string(size) + " numbers", name);
  Eigen::VectorXd result(static_cast<Eigen::Index>(size));
  for (std::size_t i = 0; i < size; ++i) {
    if (!array[i].is_number() || !std::isfinite(array[i].get<double>()))
      fail(file, "expected a finite number", name + "[" + std::to_string(i) + "]", array[i].dump());
    result[static_cast<Eigen::Index>(i)] = array[i].get<double>();
  }
  return result;
}

KeyframeFeatureOptions readFeatureOptions(const Json& root, const std::string& file) {
  const Json& f = member(root, "features", "", file);
  if (!f.is_object()) fail(file, "expected an object", "features");
  refuseUnknown(f,
                {"half_window_seconds", "pause_speed", "still_speed", "still_angular_speed",
                 "still_joint_speed", "still_force_rate", "context", "context_step_seconds"},
                "features.", file);
  KeyframeFeatureOptions o;
  o.half_window_seconds = number(f, "half_window_seconds", "features.", file);
  o.pause_speed = number(f, "pause_speed", "features.", file);
  o.still_speed = number(f, "still_speed", "features.", file);
  o.still_angular_speed = number(f, "still_angular_speed", "features.", file);
  o.still_joint_speed = number(f, "still_joint_speed", "features.", file);
  o.still_force_rate = number(f, "still_force_rate", "features.", file);
  const Json& context = member(f, "context", "features.", file);
  if (!context.is_number_integer() || context.get<long long>() < 0 ||
      context.get<long long>() > kMaxSegmenterContext)
    fail(file, "expected an integer in [0, " + std::to_string(kMaxSegmenterContext) + "]",
         "features.context", context.dump());
  o.context = static_cast<int>(context.get<long long>());
  o.context_step_seconds = number(f, "context_step_seconds", "features.", file);
  if (!(o.half_window_seconds > 0) || !(o.context_step_seconds > 0))
    fail(file, "half_window_seconds and context_step_seconds must be > 0", "features");
  return o;
}

std::vector<std::string> readNames(const Json& root, const std::vector<std::string>& expected,
                                   const std::string& file) {
  const Json& names = member(root, "feature_names", "", file);
  if (!names.is_array() || names.size() != expected.size())
    fail(file, "expected the " + std::to_string(expected.size()) + " names of the features",
         "feature_names");
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!names[i].is_string() || names[i].get<std::string>() != expected[i])
      fail(file, "expected '" + expected[i] + "'", "feature_names[" + std::to_string(i) + "]",
           names[i].dump());
  return expected;
}

SegmenterModel readModel(const Json& root, const std::string& file) {
  if (!root.is_object()) fail(file, "expected a JSON object", "");
  refuseUnknown(root, {"format", "features", "feature_names", "mean", "scale", "weights", "bias"},
                "", file);
  const Json& format = member(root, "format", "", file);
  if (format != kFormat)
    fail(file, std::string("expected \"") + kFormat + "\"", "format", format.dump());
  SegmenterModel model;
  model.features = readFeatureOptions(root, file);
  model.feature_names = readNames(root, keyframeFeatureNames(model.features), file);
  const std::size_t n = model.feature_names.size();
  model.mean = numbers(root, "mean", n, file);
  model.scale = numbers(root, "scale", n, file);
  for (std::size_t i = 0; i < n; ++i)
    if (!(model.scale[static_cast<Eigen::Index>(i)] > 0))
      fail(file, "a scale must be > 0", "scale[" + std::to_string(i) + "]");
  model.weights = numbers(root, "weights", n, file);
  model.bias = number(root, "bias", "", file);
  return model;
}

std::vector<double> toVector(const Eigen::VectorXd& v) { return {v.begin(), v.end()}; }

}  // namespace

SegmenterModel trainSegmenter(const std::vector<Demonstration>& demos,
                              const SegmenterTrainingOptions& options) {
  checkTrainingOptions(options);
  if (demos.empty()) throw UsageError("trainSegmenter: no demonstrations");
  Eigen::MatrixXd x;
  TrainingSet set;
  stackFeatures(demos, options, x, set.y);
  set.w = balancedWeights(set.y);
  SegmenterModel model;
  model.features = options.features;
  model.feature_names = keyframeFeatureNames(options.features);
  set.z = standardise(x, model);
  const Eigen::VectorXd theta = minimise(set, options);
  model.weights = theta.head(theta.size() - 1);
  model.bias = theta[theta.size() - 1];
  return model;
}

std::vector<double> nodeProbabilities(const SegmenterModel& model, const Demonstration& demo) {
  checkModel(model);
  const KeyframeFeatures features = keyframeFeatures(demo, model.features);
  const Eigen::MatrixXd z = (features.values.rowwise() - model.mean.transpose()).array().rowwise() /
                            model.scale.transpose().array();
  const Eigen::VectorXd p = ((z * model.weights).array() + model.bias).matrix().unaryExpr(&sigmoid);
  return toVector(p);
}

namespace {

/// A run of high node probability (or a weak peak alone): its samples and its peak.
struct ProbabilityRun {
  std::size_t first = 0, last = 0, peak = 0;
};

std::vector<ProbabilityRun> probabilityRuns(const std::vector<double>& p,
                                            const std::vector<double>& times,
                                            const KeyframeDetectionOptions& options) {
  if (p.size() != times.size())
    throw UsageError("keyframe events: the probabilities and times differ in length");
  const std::size_t n = p.size();
  std::vector<ProbabilityRun> runs;
  std::size_t i = 1;
  while (i + 1 < n) {
    if (p[i] < options.threshold) {
      if (p[i] >= p[i - 1] && p[i] > p[i + 1]) runs.push_back({i, i, i});
      ++i;
      continue;
    }
    std::size_t last = i;  // the run, merged over short dips below the threshold
    for (std::size_t j = i; j + 1 < n; ++j) {
      if (p[j] >= options.threshold)
        last = j;
      else if (times[j] - times[last] >= options.min_separation_seconds)
        break;
    }
    // A run from the first sample or to the last is the pause at the start or the end node.
    const bool at_start = i == 1 && p[0] >= options.threshold;
    const bool at_end = last + 2 == n && p[n - 1] >= options.threshold;
    if (!at_start && !at_end) runs.push_back({i, last, strongestSample(p, times, i, last)});
    i = last + 1;
  }
  return runs;
}

}  // namespace

std::vector<std::size_t> probabilityPeaks(const std::vector<double>& p,
                                          const std::vector<double>& times,
                                          const KeyframeDetectionOptions& options) {
  std::vector<std::size_t> peaks;
  for (const ProbabilityRun& run : probabilityRuns(p, times, options)) peaks.push_back(run.peak);
  return peaks;
}

std::vector<KeyframeEvent> keyframeEvents(const Demonstration& demo, const std::vector<double>& p,
                                          const KeyframeDetectionOptions& options) {
  const RestFinder rest(demo, options.rest_half_window_s);
  std::vector<KeyframeEvent> events;
  for (const ProbabilityRun& run : probabilityRuns(p, demo.times, options))
    events.push_back({rest.restingMiddle({run.first, run.last}, run.peak), p[run.peak]});
  return events;
}

std::vector<double> detectKeyframes(const SegmenterModel& model, const Demonstration& demo,
                                    const KeyframeDetectionOptions& options) {
  std::vector<KeyframeEvent> events = keyframeEvents(demo, nodeProbabilities(model, demo), options);
  std::erase_if(events, [&](const KeyframeEvent& e) { return e.strength < options.threshold; });
  std::stable_sort(events.begin(), events.end(),
                   [](const auto& a, const auto& b) { return a.strength > b.strength; });
  std::vector<double> keyframes{demo.times.front(), demo.times.back()};
  for (const KeyframeEvent& event : events) {
    const double t = demo.times[event.sample];
    const auto far = [&](double k) { return std::abs(t - k) >= options.min_separation_seconds; };
    if (std::all_of(keyframes.begin(), keyframes.end(), far)) keyframes.push_back(t);
  }
  std::sort(keyframes.begin(), keyframes.end());
  return keyframes;
}

std::vector<KeyframePair> pairKeyframes(const std::vector<double>& detected,
                                        const std::vector<double>& truth, double margin_seconds) {
  std::vector<std::size_t> order(detected.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return detected[a] < detected[b]; });
  std::vector<bool> paired(truth.size(), false);
  std::vector<KeyframePair> pairs;
  for (const std::size_t d : order) {
    const double t = detected[d];
    std::size_t best = truth.size();
    for (std::size_t k = 0; k < truth.size(); ++k)
      if (!paired[k] && std::abs(truth[k] - t) <= margin_seconds &&
          (best == truth.size() || std::abs(truth[k] - t) < std::abs(truth[best] - t)))
        best = k;
    if (best == truth.size()) continue;
    paired[best] = true;
    pairs.push_back({d, best});
  }
  return pairs;
}

namespace {

/// The inner keyframes (the first and last times are always nodes and are not scored).
std::vector<double> innerKeyframes(const std::vector<double>& keyframes) {
  if (keyframes.size() < 2) return {};
  return {keyframes.begin() + 1, keyframes.end() - 1};
}

}  // namespace

KeyframeScore scoreDetection(const SegmenterModel& model, const std::vector<Demonstration>& demos,
                             const KeyframeDetectionOptions& detection, double margin_seconds) {
  int matched = 0;
  std::size_t detected = 0, truth = 0;
  for (const Demonstration& demo : demos) {
    if (!demo.keyframes) throw UsageError("scoreDetection: " + demo.name + " has no keyframes");
    const std::vector<double> found = innerKeyframes(detectKeyframes(model, demo, detection));
    const std::vector<double> true_inner = innerKeyframes(*demo.keyframes);
    matched += scoreKeyframes(found, true_inner, margin_seconds).matched;
    detected += found.size();
    truth += true_inner.size();
  }
  KeyframeScore s;
  s.matched = matched;
  s.precision = detected == 0 ? 1.0 : matched / static_cast<double>(detected);
  s.recall = truth == 0 ? 1.0 : matched / static_cast<double>(truth);
  const double sum = s.precision + s.recall;
  s.f1 = sum > 0 ? 2 * s.precision * s.recall / sum : 0.0;
  return s;
}

KeyframeScore scoreKeyframes(const std::vector<double>& detected, const std::vector<double>& truth,
                             double margin_seconds) {
  KeyframeScore score;
  score.matched = static_cast<int>(pairKeyframes(detected, truth, margin_seconds).size());
  score.precision = detected.empty() ? 1.0 : score.matched / static_cast<double>(detected.size());
  score.recall = truth.empty() ? 1.0 : score.matched / static_cast<double>(truth.size());
  const double sum = score.precision + score.recall;
  score.f1 = sum > 0 ? 2 * score.precision * score.recall / sum : 0.0;
  return score;
}

void saveSegmenter(const SegmenterModel& model, const std::filesystem::path& file) {
  checkModel(model);
  const KeyframeFeatureOptions& f = model.features;
  const Json root = {{"format", kFormat},
                     {"features",
                      {{"half_window_seconds", f.half_window_seconds},
                       {"pause_speed", f.pause_speed},
                       {"still_speed", f.still_speed},
                       {"still_angular_speed", f.still_angular_speed},
                       {"still_joint_speed", f.still_joint_speed},
                       {"still_force_rate", f.still_force_rate},
                       {"context", f.context},
                       {"context_step_seconds", f.context_step_seconds}}},
                     {"feature_names", model.feature_names},
                     {"mean", toVector(model.mean)},
                     {"scale", toVector(model.scale)},
                     {"weights", toVector(model.weights)},
                     {"bias", model.bias}};
  writeFileAtomically(file, root.dump(2) + "\n");
}

SegmenterModel loadSegmenter(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) fail(file.string(), "cannot read the file", "");
  std::error_code error;
  if (const auto bytes = std::filesystem::file_size(file, error);
      !error && bytes > kMaxSegmenterBytes)
    fail(file.string(),
         "file too large: " + std::to_string(bytes) + " bytes, at most " +
             std::to_string(kMaxSegmenterBytes) + " (16 MiB) are read",
         "");
  std::ostringstream text;
  text << in.rdbuf();
  Json root;
  try {
    root = Json::parse(text.str());
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number overflow
    fail(file.string(), std::string("invalid JSON: ") + e.what(), "");
  }
  return readModel(root, file.string());
}

}  // namespace stratagem::learning
