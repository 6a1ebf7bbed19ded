// MultipartReader: multipart/form-data bodies read in pieces of every size give the same parts;
// boundaries look-alikes inside content stay content; malformed bodies are told apart from
// complete ones.

#include "service/MultipartReader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace plumb::service {
namespace {

struct Read {
  std::vector<MultipartPart> parts;
  std::vector<std::string> contents;
  bool ok = true;
  bool complete = false;
  std::string error;
};

// Reads `body` in pieces cut at `cuts` (offsets, ascending).
Read readInPieces(const std::string& boundary, const std::string& body,
                  const std::vector<std::size_t>& cuts, int refuseAfterParts = -1) {
  Read out;
  MultipartReader reader(
      boundary,
      [&](const MultipartPart& part) {
        out.parts.push_back(part);
        out.contents.emplace_back();
        return refuseAfterParts < 0 || int(out.parts.size()) <= refuseAfterParts;
      },
      [&](const char* data, std::size_t size) {
        out.contents.back().append(data, size);
        return true;
      });
  std::size_t at = 0;
  std::vector<std::size_t> ends = cuts;
  ends.push_back(body.size());
  for (std::size_t end : ends) {
    if (end < at) continue;
    out.ok = reader.consume(body.data() + at, end - at) && out.ok;
    at = end;
  }
  out.complete = reader.complete();
  out.error = reader.error();
  return out;
}

Read readWhole(const std::string& boundary, const std::string& body) {
  return readInPieces(boundary, body, {});
}

std::string part(const std::string& boundary, const std::string& disposition,
                 const std::string& content) {
  return "--" + boundary + "\r\nContent-Disposition: form-data; " + disposition +
         "\r\nContent-Type: application/octet-stream\r\n\r\n" + content + "\r\n";
}

const std::string kBoundary = "------------------------d74496d66958873e";

// Content that holds what a boundary starts with, and bytes of every value.
std::string trickyContent() {
  std::string content = "a\r\n--" + kBoundary.substr(0, 20) + "\r\n-" + kBoundary + "x";
  for (int b = 0; b < 256; ++b) content += char(b);
  return content + "\r\n\r\n--";
}

std::string twoFiles() {
  return "preamble to ignore\r\n" +
         part(kBoundary, R"(name="file"; filename="a.plumbpack")", trickyContent()) +
         part(kBoundary, R"(name="file"; filename="b.bin")", "") + "--" + kBoundary +
         "--\r\nepilogue";
}

TEST(MultipartReader, EveryCutGivesTheSameParts) {
  const std::string body = twoFiles();
  for (std::size_t cut = 0; cut <= body.size(); ++cut) {
    const Read r = readInPieces(kBoundary, body, {cut});
    ASSERT_TRUE(r.ok) << "cut at " << cut << ": " << r.error;
    ASSERT_TRUE(r.complete) << "cut at " << cut;
    ASSERT_EQ(r.parts.size(), 2u) << "cut at " << cut;
    EXPECT_EQ(r.parts[0].filename, "a.plumbpack");
    EXPECT_EQ(r.parts[0].name, "file");
    EXPECT_EQ(r.contents[0], trickyContent()) << "cut at " << cut;
    EXPECT_EQ(r.parts[1].filename, "b.bin");
    EXPECT_EQ(r.contents[1], "");
  }
}

TEST(MultipartReader, OneByteAtATimeGivesTheSameParts) {
  const std::string body = twoFiles();
  std::vector<std::size_t> cuts;
  for (std::size_t i = 1; i < body.size(); ++i) cuts.push_back(i);
  const Read r = readInPieces(kBoundary, body, cuts);
  ASSERT_TRUE(r.complete) << r.error;
  ASSERT_EQ(r.contents.size(), 2u);
  EXPECT_EQ(r.contents[0], trickyContent());
}

TEST(MultipartReader, FileNamesAreReadAsBrowsersAndCurlWriteThem) {
  const auto nameOf = [](const std::string& disposition) {
    const Read r = readWhole("b", part("b", disposition, "x") + "--b--");
    return r.parts.empty() ? std::string("(no part)") : r.parts[0].filename;
  };
  EXPECT_EQ(nameOf(R"(name="file"; filename="C:\Users\me\site.plumbpack")"),
            R"(C:\Users\me\site.plumbpack)");
  EXPECT_EQ(nameOf(R"(name="file"; filename=plain.bin)"), "plain.bin");
  EXPECT_EQ(nameOf(R"(name="file"; filename="caf%C3%A9.bin"; filename*=UTF-8''caf%C3%A9.bin)"),
            "caf\xc3\xa9.bin");
  EXPECT_EQ(nameOf(R"(NAME="file"; FILENAME="upper.bin")"), "upper.bin");
  EXPECT_EQ(nameOf(R"(name="field")"), "");
  EXPECT_EQ(nameOf(R"(name="file"; filename="a;b=c.bin")"), "a;b=c.bin");
}

TEST(MultipartReader, ABodyThatBeginsWithItsBoundaryOrHasNoPartHeadersIsRead) {
  Read r = readWhole("b", "--b\r\n\r\nbare\r\n--b--");
  ASSERT_TRUE(r.complete) << r.error;
  ASSERT_EQ(r.contents.size(), 1u);
  EXPECT_EQ(r.contents[0], "bare");
  r = readWhole("b", "--b  \r\nContent-Disposition: form-data; name=x\r\n\r\ny\r\n--b--");
  ASSERT_TRUE(r.complete) << r.error;  // blanks after a boundary are allowed
  EXPECT_EQ(r.contents[0], "y");
}

TEST(MultipartReader, MalformedBodiesAreToldApart) {
  Read r = readWhole("b", part("b", R"(name="file"; filename="a")", "cut off here"));
  EXPECT_FALSE(r.complete);  // no closing boundary
  EXPECT_TRUE(r.ok);
  r = readWhole("b", "--b\r\nContent-Disposition: form-data; name=\"" + std::string(9000, 'n'));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("too long"), std::string::npos) << r.error;
  r = readWhole("b", "--bX\r\n\r\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("line end"), std::string::npos) << r.error;
  r = readWhole("b", "no boundary at all");
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.parts.empty());
}

TEST(MultipartReader, ACallbackThatRefusesStopsTheReader) {
  const Read r = readInPieces(kBoundary, twoFiles(), {}, 1);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.parts.size(), 2u);  // the second part's headers were refused
  EXPECT_TRUE(r.error.empty());   // refused, not malformed
}

TEST(MultipartReader, TheBoundaryComesFromTheContentType) {
  EXPECT_EQ(MultipartReader::boundaryOf("multipart/form-data; boundary=abc"), "abc");
  EXPECT_EQ(MultipartReader::boundaryOf("Multipart/Form-Data; charset=x; BOUNDARY=\"a b\""), "a b");
  EXPECT_EQ(MultipartReader::boundaryOf("multipart/form-data; boundary=abc; charset=utf-8"), "abc");
  EXPECT_EQ(MultipartReader::boundaryOf("application/json; boundary=abc"), "");
  EXPECT_EQ(MultipartReader::boundaryOf("multipart/form-data"), "");
  EXPECT_EQ(MultipartReader::boundaryOf("multipart/form-data; boundary=" + std::string(71, 'x')),
            "");
}

}  // namespace
}  // namespace plumb::service
