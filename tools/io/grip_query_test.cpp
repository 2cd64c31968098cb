// grip_query_test.cpp - the fast path of motion and track (issue 21,
// grip_query.hpp): which lines the plain-shape reader takes, and that every
// line gets the JSON path's answer, byte for byte (a line with "backend":
// "fast" added takes the JSON path on the same number type).
#include "dexrot/io/grip_query.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace dexrot::io::test;
namespace io = dexrot::io;
using nlohmann::json;

const std::string kGrip = R"("polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0])";

std::string motion_line(const std::string& rest) { return R"({"op":"motion",)" + kGrip + "," + rest + "}"; }

/// The line's answer through the JSON path: "backend":"fast" added (not a key of the plain shape).
std::string json_path_answer(const std::string& line) {
  std::string with = line;
  with.insert(with.find('{') + 1, R"("backend":"fast",)");
  return io::answer_line(with);
}

TEST(GripLine, ReadsThePlainShape) {
  const std::vector<std::string> taken = {
      motion_line(R"("t":"1/5")"),
      motion_line(R"("t":-3,"id":7)"),
      motion_line(R"("t":"-0/4","id":"a b/c")"),
      R"( { "op" : "track" , "k" : 1 , )" + kGrip + R"( , "t" : "999999999999999999/7" } )",
      R"({"t":"1/5","Q":[1,0],"P":["1/3",1],"j":0,"i":2,"polygon":[[0,0],[4,0],[1,3]],"op":"motion"})",
      motion_line(R"("t":"1/5","id":-1234567890123456789)"),
  };
  for (const auto& line : taken) {
    auto g = io::read_grip_line(line);
    ASSERT_TRUE(g.has_value()) << line;
    EXPECT_EQ(g->query.polygon.size(), 3u);
    EXPECT_EQ(io::answer_line(line), json_path_answer(line)) << line;
  }
  auto g = io::read_grip_line(taken[1]);
  EXPECT_EQ(g->id_text, "7");
  EXPECT_EQ(io::read_grip_line(taken[2])->id_text, "\"a b/c\"");
  EXPECT_EQ(io::read_grip_line(taken[3])->query.op, io::GripOp::track);
}

TEST(GripLine, GivesUpOnEveryOtherShape) {
  const std::vector<std::string> other = {
      motion_line(R"("t":"1/5","backend":"fast")"),      // another key
      motion_line(R"("t":"1/5","budget":10)"),
      motion_line(R"("t":"1/5","t":"1/7")"),             // a repeated key (the JSON path keeps the last)
      motion_line(R"("t":0.5)"), motion_line(R"("t":1e2)"), motion_line(R"("t":01)"),  // not integers
      motion_line(R"("t":"+1/5")"), motion_line(R"("t":"0.2")"), motion_line(R"("t":"1/0")"),
      motion_line(R"("t":"1234567890123456789/2")"),      // 19 digits
      motion_line(R"("t":1234567890123456789)"),
      motion_line(R"("t":"\u0031")"),                      // an escape
      motion_line(R"("t":"1/5","id":[1])"), motion_line(R"("t":"1/5","id":1.5)"),
      motion_line(R"("t":"1/5","id":null)"), motion_line(R"("t":"1/5","id":"\u00e9")"),
      motion_line(R"("t":"1/5","k":1)"),                  // motion with a k
      R"({"op":"track",)" + kGrip + R"(,"t":"1/5"})",      // track without one
      R"({"op":"regions",)" + kGrip + R"(,"t":"1/5"})",
      R"({"op":"motion","polygon":[],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5"})",
      R"({"op":"motion","polygon":[[0,0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5"})",
      R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":"2","j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5"})",
      motion_line(R"("t":"1/5")") + " x", motion_line(R"("t":"1/5")") + ",",
      "\xEF\xBB\xBF" + motion_line(R"("t":"1/5")"),        // a byte order mark
      motion_line(R"("t":"1/5")").substr(1),
      "",
  };
  for (const auto& line : other) {
    EXPECT_FALSE(io::read_grip_line(line).has_value()) << line;
    // Valid JSON: the same answer as through the JSON path (a malformed line's message names a column).
    if (json::accept(line) && line.find("backend") == std::string::npos)
      EXPECT_EQ(io::answer_line(line), json_path_answer(line)) << line;
  }
}

TEST(GripLine, ErrorsAreTheJsonPathAnswers) {
  const std::vector<std::string> bad = {
      R"({"op":"motion","polygon":[[0,0],[1,3],[4,0]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5","id":1})",
      R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[2,1],"t":"1/5"})",
      R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":2,"P":["1/3",1],"Q":[1,0],"t":"1/5"})",
      R"({"op":"motion","polygon":[[0,0],[4,0],[8,0]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5"})",
      R"({"op":"track","k":2,)" + kGrip + R"(,"t":"1/5"})",
      R"({"op":"track","k":-1,)" + kGrip + R"(,"t":"1/5"})",
      R"({"op":"track","k":3,)" + kGrip + R"(,"t":"1/5"})",
  };
  for (const auto& line : bad) {
    ASSERT_TRUE(io::read_grip_line(line).has_value()) << line;
    const std::string got = io::answer_line(line);
    EXPECT_NE(code_of(json::parse(got)), "") << got;
    EXPECT_EQ(got, json_path_answer(line)) << line;
    EXPECT_EQ(io::grip_answer_line(line), std::nullopt) << line;  // the fast path gave up
  }
}

TEST(GripLine, PlainRationals) {
  for (const char* s : {"0", "-0", "7", "-12/5", "000123/0004", "999999999999999999", "1/999999999999999999"})
    EXPECT_TRUE(io::is_plain_rational(s)) << s;
  for (const char* s : {"", "-", "/2", "1/", "1/0", "1/000", "+1", "1.5", "1e3", " 1", "1 ", "1/2/3", "--1",
                        "1234567890123456789", "1/1234567890123456789"})
    EXPECT_FALSE(io::is_plain_rational(s)) << s;
}

}  // namespace
