#include "parser/tokenizer.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace entropic {
namespace {

Tokenizer tokenize(const std::string& text) {
  return Tokenizer(text, source_file("t.pbrt"));
}

std::string error_of(const std::string& text) {
  Tokenizer tokens = tokenize(text);
  try {
    while (tokens.next().kind != TokenKind::End) {
    }
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Tokenizer, KindsTextAndPositions) {
  Tokenizer t = tokenize("Shape \"sphere\" # a comment [ 1 ]\n  \"float radius\" [ 1.5 ]\n");
  struct Expected {
    TokenKind kind;
    const char* text;
    int line, column;
  };
  const Expected expected[] = {{TokenKind::Identifier, "Shape", 1, 1},
                               {TokenKind::String, "sphere", 1, 7},
                               {TokenKind::String, "float radius", 2, 3},
                               {TokenKind::OpenBracket, "[", 2, 18},
                               {TokenKind::Number, "1.5", 2, 20},
                               {TokenKind::CloseBracket, "]", 2, 24},
                               {TokenKind::End, "", 3, 1}};
  for (const Expected& e : expected) {
    Token tok = t.next();
    EXPECT_EQ(tok.kind, e.kind) << e.text;
    EXPECT_EQ(tok.text, e.text);
    EXPECT_EQ(tok.loc.to_string(), fmt::format("t.pbrt:{}:{}", e.line, e.column)) << e.text;
  }
  EXPECT_EQ(t.next().kind, TokenKind::End);  // stays at the end
}

TEST(Tokenizer, BracketsNeedNoSpaces) {
  Tokenizer t = tokenize("[1 2]\"a\"[\"b\"]");
  std::string kinds;
  for (Token tok = t.next(); tok.kind != TokenKind::End; tok = t.next())
    kinds += tok.kind == TokenKind::OpenBracket    ? "["
             : tok.kind == TokenKind::CloseBracket ? "]"
             : tok.kind == TokenKind::Number       ? "n"
                                                   : "s";
  EXPECT_EQ(kinds, "[nn]s[s]");
}

TEST(Tokenizer, PeekDoesNotConsume) {
  Tokenizer t = tokenize("A B");
  EXPECT_EQ(t.peek().text, "A");
  EXPECT_EQ(t.peek().text, "A");
  EXPECT_EQ(t.next().text, "A");
  EXPECT_EQ(t.next().text, "B");
}

TEST(Tokenizer, Numbers) {
  Tokenizer t = tokenize("7 -2.5e3 .5 +3 -0 1E-2 12.");
  const double values[] = {7, -2500, 0.5, 3, 0, 0.01, 12};
  const bool integral[] = {true, false, false, true, true, false, false};
  for (int i = 0; i < 7; ++i) {
    Token tok = t.next();
    ASSERT_EQ(tok.kind, TokenKind::Number) << i;
    EXPECT_DOUBLE_EQ(tok.number, values[i]) << i;
    EXPECT_EQ(tok.integral, integral[i]) << i;
  }
}

TEST(Tokenizer, StringEscapes) {
  Tokenizer t = tokenize(R"("a\"b\\c\nd\te\'f" "")");
  EXPECT_EQ(t.next().text, "a\"b\\c\nd\te'f");
  Token empty = t.next();
  EXPECT_EQ(empty.kind, TokenKind::String);
  EXPECT_EQ(empty.text, "");
}

TEST(Tokenizer, LineCountingAcrossCommentsAndCrLf) {
  Tokenizer t = tokenize("# one\r\n#two\r\n\tWorldBegin");
  EXPECT_EQ(t.next().loc.to_string(), "t.pbrt:3:2");
}

TEST(Tokenizer, AByteOrderMarkIsSkipped) {
  Tokenizer t = tokenize("\xEF\xBB\xBFWorldBegin");
  Token first = t.next();
  EXPECT_EQ(first.text, "WorldBegin");
  EXPECT_EQ(first.loc.to_string(), "t.pbrt:1:1");
  // Only at the start: elsewhere its first byte is still no part of the language.
  EXPECT_EQ(error_of("Shape \xEF\xBB\xBF"),
            "t.pbrt:1:7: error: unexpected character byte 0xef (is this a binary file?)");
}

TEST(Tokenizer, Errors) {
  EXPECT_EQ(error_of("Shape \"sphere"), "t.pbrt:1:7: error: unterminated string");
  EXPECT_EQ(error_of("Shape \"sph\nere\""), "t.pbrt:1:7: error: unterminated string");
  EXPECT_EQ(error_of("  \"a\\qb\""), "t.pbrt:1:5: error: unknown escape sequence '\\q' in string");
  EXPECT_EQ(error_of("\n Translate 1.2.3 0 0"), "t.pbrt:2:12: error: invalid number '1.2.3'");
  EXPECT_EQ(error_of("Translate 1 2 3x"), "t.pbrt:1:15: error: invalid number '3x'");
  EXPECT_EQ(error_of("Shape{"), "t.pbrt:1:6: error: unexpected character '{'");
  EXPECT_EQ(error_of(std::string("Shape\x01")),
            "t.pbrt:1:6: error: unexpected character byte 0x01 (is this a binary file?)");
}

TEST(Tokenizer, MissingFile) {
  FileLoc at{source_file("main.pbrt"), 4, 2};
  try {
    Tokenizer::from_file("/nonexistent/x.pbrt", at);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "main.pbrt:4:2: error: cannot read scene file '/nonexistent/x.pbrt': "
                 "No such file or directory");
  }
}

TEST(Tokenizer, DirectoryIsNotAFile) {
  std::string dir = std::filesystem::temp_directory_path().string();
  try {
    Tokenizer::from_file(dir, FileLoc{});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.what(), "<command line>: error: cannot read scene file '" + dir + "': it is a directory");
  }
}

TEST(Tokenizer, Describe) {
  Tokenizer t = tokenize("Shape \"s\" [ 2");
  EXPECT_EQ(describe(t.next()), "'Shape'");
  EXPECT_EQ(describe(t.next()), "\"s\"");
  EXPECT_EQ(describe(t.next()), "'['");
  EXPECT_EQ(describe(t.next()), "'2'");
  EXPECT_EQ(describe(t.next()), "end of file");
}

}  // namespace
}  // namespace entropic
