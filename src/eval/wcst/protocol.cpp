#include "hybridcat/eval/wcst/protocol.h"

#include <limits>

namespace hybridcat::eval::wcst {

Protocol Protocol::paper() { return Protocol{}; }

Protocol Protocol::standard() {
  Protocol protocol;
  protocol.without_key_cards = false;
  protocol.passes = 2;
  protocol.run_length = 10;
  protocol.categories = 6;
  protocol.card_cap = 128;
  return protocol;
}

Result<Protocol> Protocol::byName(std::string_view name) {
  if (name == "paper") return paper();
  if (name == "standard") return standard();
  return Error{ErrorCode::InvalidArgument,
               "unknown protocol '" + std::string(name) + "' (known: paper, standard)"};
}

std::size_t Protocol::maxCards() const {
  const std::size_t deck = without_key_cards ? 60 : 64;
  return passes == 0 ? card_cap : std::min(card_cap, passes * deck);
}

std::optional<Error> Protocol::validate() const {
  if (run_length == 0) return Error{ErrorCode::InvalidArgument, "run length must be at least 1"};
  if (categories == 0) return Error{ErrorCode::InvalidArgument, "categories must be at least 1"};
  if (card_cap == 0) return Error{ErrorCode::InvalidArgument, "card cap must be at least 1"};
  return std::nullopt;
}

Examiner::Examiner(const Protocol& protocol, std::uint64_t seed)
    : protocol_(protocol), rng_(seed), deck_(allCards(protocol.without_key_cards)) {
  position_ = deck_.size();  // the first nextCard() shuffles
}

bool Examiner::running() const {
  if (completed_ >= protocol_.categories) return false;
  if (dealt_ >= protocol_.maxCards()) return false;
  return true;
}

const Card& Examiner::nextCard() {
  if (position_ == deck_.size()) {
    for (std::size_t i = deck_.size(); i > 1; --i)
      std::swap(deck_[i - 1], deck_[rng_.uniformIndex(i)]);
    position_ = 0;
    ++passes_dealt_;
  }
  current_ = deck_[position_++];
  ++dealt_;
  return current_;
}

bool Examiner::sort(std::size_t pile) {
  const bool correct = correctPile(current_, rule_) == pile;
  if (!correct) {
    in_a_row_ = 0;
    return false;
  }
  if (++in_a_row_ == protocol_.run_length) {
    ++completed_;
    in_a_row_ = 0;
    rule_ = static_cast<Dimension>((static_cast<std::size_t>(rule_) + 1) % kDimensionCount);
  }
  return true;
}

}  // namespace hybridcat::eval::wcst
