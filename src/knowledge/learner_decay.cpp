// decay = unseen (docs/algorithm.md, D52): a category that stops being seen fades. How long a
// silence is too long follows from the category's own objects: a kind seen every few objects
// is missed soon; one seen once is given as long as the slowest of the kinds that came back, or
// one kind among those the categories hold, takes to come back.

#include <algorithm>
#include <cmath>

#include "learner_impl.h"

namespace hybridcat::knowledge {

void Learner::Impl::noteSeen(Category& category) const {
  if (options.decay == Decay::Off) return;
  if (category.first_seen == 0) category.first_seen = step;
  category.last_seen = step;
}

bool Learner::Impl::unseenTooLong(const Category& category,
                                  double prior_gap,
                                  double allowed) const {
  // The category's rate of objects: its objects over the steps from its first to its latest,
  // plus one gap of `prior_gap` steps so that a category of one object has a rate at all. A
  // kind recurring at that rate is silent this long with a chance of at most decay_risk
  // (`allowed` is log(1 / decay_risk)), over each of its objects' gaps so far (hence
  // log(objects)). Asked of every category at every step: no division, and a logarithm only
  // for the few that are close.
  const double objects = static_cast<double>(category.objects);
  const double span = static_cast<double>(category.last_seen - category.first_seen);
  const double silence = static_cast<double>(step - category.last_seen);
  const double expected_times_exposure = silence * objects;  // expected * (span + prior_gap)
  const double exposure = span + prior_gap;
  if (expected_times_exposure <= allowed * exposure) return false;
  return expected_times_exposure > (allowed + std::log(objects)) * exposure;
}

std::size_t Learner::Impl::fadeUnseen() {
  if (options.decay == Decay::Off || by_age.empty()) return 0;
  // What one object of a kind says about how soon its kind comes back: no sooner than one kind
  // in a world of as many kinds as the categories hold (their joints, D45, tell apart the kinds
  // a merged category took in; one per category without them), and no sooner than the slowest
  // kind that has come back takes between its objects (the largest span / (objects - 1),
  // compared by cross-multiplying).
  std::size_t kinds = 0;
  std::uint64_t slowest_span = 0, slowest_gaps = 1;
  for (const std::size_t slot : by_age) {
    const Category& category = slots[slot];
    kinds += std::max<std::size_t>(1, category.joints.size());
    if (category.objects < 2) continue;
    const std::uint64_t span = category.last_seen - category.first_seen;
    const auto gaps = static_cast<std::uint64_t>(category.objects - 1);
    if (span * slowest_gaps > slowest_span * gaps) {
      slowest_span = span;
      slowest_gaps = gaps;
    }
  }
  const double slowest_gap = static_cast<double>(slowest_span) / static_cast<double>(slowest_gaps);
  const double prior_gap = std::max(static_cast<double>(kinds), slowest_gap);
  const double allowed = -std::log(options.decay_risk);
  std::size_t faded_count = 0;
  for (std::size_t i = 0; i < by_age.size();) {
    const std::size_t slot = by_age[i];
    if (!unseenTooLong(slots[slot], prior_gap, allowed)) {
      ++i;
      continue;
    }
    const CategoryId gone = slots[slot].id;
    Event faded{Event::Kind::Faded, step, gone};
    faded.amount = static_cast<double>(slots[slot].objects);
    removeSlot(slot);  // takes it out of by_age, so i now names the next one
    emit(faded);
    emit({Event::Kind::Removed, step, gone});
    ++faded_count;
  }
  return faded_count;
}

}  // namespace hybridcat::knowledge
