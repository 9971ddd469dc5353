#include "mgf/mgf_numbers.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <limits>

namespace entropic {

namespace {

bool is_real(const std::string& w) {
  size_t i = 0, digits = 0;
  if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
  while (i < w.size() && std::isdigit((unsigned char)w[i])) ++i, ++digits;
  if (i < w.size() && w[i] == '.') {
    ++i;
    while (i < w.size() && std::isdigit((unsigned char)w[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < w.size() && std::isdigit((unsigned char)w[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == w.size();
}

}  // namespace

double parse_mgf_real(const std::string& word, const char* what, const FileLoc& loc) {
  if (!is_real(word)) throw_error(loc, "'{}': '{}' is not a number", what, printable_word(word));
  return std::strtod(word.c_str(), nullptr);
}

int parse_mgf_integer(const std::string& word, const char* what, const FileLoc& loc) {
  size_t i = (!word.empty() && (word[0] == '+' || word[0] == '-')) ? 1 : 0;
  bool ok = i < word.size();
  for (size_t k = i; k < word.size() && ok; ++k) ok = std::isdigit((unsigned char)word[k]);
  if (!ok) throw_error(loc, "'{}': '{}' is not an integer", what, printable_word(word));
  constexpr long long limit = std::numeric_limits<int>::max();
  errno = 0;
  long long v = std::strtoll(word.c_str(), nullptr, 10);
  if (errno == ERANGE || v > limit || v < -limit)
    throw_error(loc, "'{}': {} is outside the integer range -{} to {}", what, word, limit, limit);
  return int(v);
}

}  // namespace entropic
