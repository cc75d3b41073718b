// The .inp line syntax: what CalculiX accepts as a keyword line and data line.

#include <gtest/gtest.h>

#include "fem/inp_syntax.hpp"

namespace {

using namespace myofem::fem::inp;

TEST(InpSyntax, SplitsAtCommasKeepingEmptyTokens) {
  std::vector<std::string_view> tokens;
  split_commas(" 1,\t2.5 , ,x,", tokens);
  ASSERT_EQ(tokens.size(), 5u);
  EXPECT_EQ(tokens[0], "1");
  EXPECT_EQ(tokens[1], "2.5");
  EXPECT_EQ(tokens[2], "");
  EXPECT_EQ(tokens[3], "x");
  EXPECT_EQ(tokens[4], "");
  split_commas("", tokens);
  EXPECT_EQ(tokens.size(), 1u);
}

TEST(InpSyntax, KeywordNameIsUpperCaseWithSingleSpaces) {
  const Keyword kw = parse_keyword("solid   Section , elset = \"Muscle\", Material=rubber,GENERATE");
  EXPECT_EQ(kw.name, "SOLID SECTION");
  ASSERT_NE(kw.find("ELSET"), nullptr);
  EXPECT_EQ(*kw.find("ELSET"), "Muscle");  // values as written, unquoted
  EXPECT_EQ(*kw.find("MATERIAL"), "rubber");
  ASSERT_NE(kw.find("GENERATE"), nullptr);  // a bare parameter
  EXPECT_EQ(*kw.find("GENERATE"), "");
  EXPECT_EQ(kw.find("TYPE"), nullptr);
}

TEST(InpSyntax, TrimsDeckBlanksAndQuotesLongTokensShort) {
  EXPECT_EQ(trim(" \t x y \r"), "x y");
  EXPECT_EQ(upper("c3d20r"), "C3D20R");
  EXPECT_EQ(unquote("\"a b\""), "a b");
  EXPECT_EQ(unquote("\"a"), "\"a");
  EXPECT_EQ(quote_token("abc"), "'abc'");
  const std::string shown = quote_token(std::string(100, 'z'));
  EXPECT_EQ(shown, "'" + std::string(40, 'z') + "...'");
}

}  // namespace
