// Splits pbrt scene text into tokens, each stamped with its file:line:column.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/error.h"

namespace entropic {

enum class TokenKind {
  Identifier,    // a bare word: directive names, true/false, StartTime, ...
  Number,        // 1, -2.5, .5e-3, ...
  String,        // "..." with escapes resolved
  OpenBracket,   // [
  CloseBracket,  // ]
  End            // end of the input
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;       // identifier or number as written; a string's unescaped contents
  double number = 0;      // the value of a Number
  bool integral = false;  // a Number written without '.', exponent, inf or nan
  FileLoc loc;
};

// How a token reads in an error message: "'Shape'", "\"diffuse\"", "'['", "end of file".
std::string describe(const Token& token);

class Tokenizer {
 public:
  Tokenizer(std::string text, std::shared_ptr<const SourceFile> file);
  // Reads `path`, which was named at `requested_at` (its include chain); an unreadable file
  // is a SceneError there.
  static Tokenizer from_file(const std::string& path, const FileLoc& requested_at);

  Token next();         // the End token once the input is exhausted (and ever after)
  const Token& peek();  // the token next() will return

 private:
  Token scan();
  FileLoc here() const { return FileLoc{file_, line_, column_}; }
  void advance();  // one character, tracking line and column
  void skip_space_and_comments();
  Token scan_string();
  Token scan_word();

  std::string text_;
  std::shared_ptr<const SourceFile> file_;
  size_t pos_ = 0;
  int line_ = 1, column_ = 1;
  std::optional<Token> peeked_;
};

}  // namespace entropic
