#include "parser/tokenizer.h"

#include <cctype>
#include <charconv>

#include "core/file_path.h"

namespace entropic {

namespace {

// A character for an error message: quoted if printable, as a byte value otherwise (binary
// files must not put control characters on the terminal).
std::string printable(char c) {
  unsigned char u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return fmt::format("'{}'", c);
  return fmt::format("byte 0x{:02x} (is this a binary file?)", u);
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool ends_word(char c) { return is_space(c) || c == '"' || c == '[' || c == ']' || c == '#'; }
bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::String:
      return fmt::format("\"{}\"", token.text);
    case TokenKind::OpenBracket:
      return "'['";
    case TokenKind::CloseBracket:
      return "']'";
    case TokenKind::End:
      return "end of file";
    default:
      return fmt::format("'{}'", token.text);
  }
}

Tokenizer::Tokenizer(std::string text, std::shared_ptr<const SourceFile> file)
    : text_(std::move(text)), file_(std::move(file)) {
  // A UTF-8 byte-order mark, which some editors write, is not part of the scene; columns
  // still count from the first character after it.
  if (text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
}

Tokenizer Tokenizer::from_file(const std::string& path, const FileLoc& requested_at) {
  try {
    return Tokenizer(read_file(path), source_file(path, requested_at));
  } catch (const FileReadError& e) {
    throw_error(requested_at, "cannot read scene file '{}': {}", path, e.what());
  }
}

Token Tokenizer::next() {
  if (peeked_) {
    Token t = std::move(*peeked_);
    peeked_.reset();
    return t;
  }
  return scan();
}

const Token& Tokenizer::peek() {
  if (!peeked_) peeked_ = scan();
  return *peeked_;
}

void Tokenizer::advance() {
  if (text_[pos_++] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
}

void Tokenizer::skip_space_and_comments() {
  while (pos_ < text_.size()) {
    if (is_space(text_[pos_])) {
      advance();
    } else if (text_[pos_] == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') advance();
    } else {
      return;
    }
  }
}

Token Tokenizer::scan() {
  skip_space_and_comments();
  Token t;
  t.loc = here();
  if (pos_ >= text_.size()) return t;
  char c = text_[pos_];
  if (c == '"') return scan_string();
  if (c == '[' || c == ']') {
    t.kind = c == '[' ? TokenKind::OpenBracket : TokenKind::CloseBracket;
    t.text = std::string(1, c);
    advance();
    return t;
  }
  return scan_word();
}

Token Tokenizer::scan_string() {
  Token t;
  t.kind = TokenKind::String;
  t.loc = here();
  advance();  // the opening quote
  while (true) {
    if (pos_ >= text_.size() || text_[pos_] == '\n') throw_error(t.loc, "unterminated string");
    char c = text_[pos_];
    if (c == '"') {
      advance();
      return t;
    }
    if (c != '\\') {
      t.text += c;
      advance();
      continue;
    }
    FileLoc escape_loc = here();
    advance();
    if (pos_ >= text_.size()) throw_error(t.loc, "unterminated string");
    switch (text_[pos_]) {
      case 'b':
        t.text += '\b';
        break;
      case 'f':
        t.text += '\f';
        break;
      case 'n':
        t.text += '\n';
        break;
      case 'r':
        t.text += '\r';
        break;
      case 't':
        t.text += '\t';
        break;
      case '\\':
        t.text += '\\';
        break;
      case '\'':
        t.text += '\'';
        break;
      case '"':
        t.text += '"';
        break;
      default:
        throw_error(escape_loc, "unknown escape sequence '\\{}' in string", text_[pos_]);
    }
    advance();
  }
}

Token Tokenizer::scan_word() {
  Token t;
  t.loc = here();
  size_t start = pos_;
  while (pos_ < text_.size() && !ends_word(text_[pos_])) advance();
  t.text = text_.substr(start, pos_ - start);

  char first = t.text[0];
  if (std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' ||
      first == '.') {
    // from_chars does not take a leading '+', which pbrt files may use.
    const char* begin = t.text.data() + (first == '+' ? 1 : 0);
    const char* end = t.text.data() + t.text.size();
    auto [ptr, ec] = std::from_chars(begin, end, t.number);
    if (ec != std::errc() || ptr != end) throw_error(t.loc, "invalid number '{}'", t.text);
    t.kind = TokenKind::Number;
    t.integral = t.text.find_first_of(".eEiInN") == std::string::npos;
    return t;
  }
  for (size_t i = 0; i < t.text.size(); ++i)
    if (!is_identifier_char(t.text[i]))
      throw_error(FileLoc{file_, t.loc.line, t.loc.column + int(i)}, "unexpected character {}",
                  printable(t.text[i]));
  t.kind = TokenKind::Identifier;
  return t;
}

}  // namespace entropic
