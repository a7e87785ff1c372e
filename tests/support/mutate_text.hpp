#pragma once
// Random edits of a valid input, for the tests that feed readers and the server mutated input:
// one to three edits of a byte, a cut, a copied run, an awkward value in place of a number or
// word, or an inserted punctuation mark. `Random` has below(n), a number in [0, n).
#include <algorithm>
#include <cctype>
#include <span>
#include <string>
#include <string_view>

namespace sms::test {

template <typename Random>
std::string mutate_text(std::string text, Random& rng, std::span<const char* const> awkward, std::string_view inserted) {
  const int edits = 1 + static_cast<int>(rng.below(3));
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = rng.below(text.size());
    switch (rng.below(5)) {
      case 0: text[at] = static_cast<char>(rng.below(256)); break;
      case 1: text.erase(at, 1 + rng.below(std::min<std::size_t>(40, text.size() - at))); break;
      case 2: text.insert(at, text.substr(rng.below(text.size()), 1 + rng.below(30))); break;
      case 3: {
        std::size_t end = at;
        while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '.' || text[end] == '-')) ++end;
        text.replace(at, end - at, awkward[rng.below(awkward.size())]);
        break;
      }
      default: text.insert(at, 1, inserted[rng.below(inserted.size())]); break;
    }
  }
  return text;
}

}  // namespace sms::test
