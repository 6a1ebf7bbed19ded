#pragma once
// A streaming reader of multipart/form-data bodies (RFC 7578, RFC 2046 section 5.1), as the
// Device Portal's upload API receives them: bytes arrive in pieces of any size; each part's
// headers are handed over once they are whole, its content as it arrives. Nothing is held but
// a part's headers (at most kMaxPartHeaderBytes) and the few bytes that could begin a
// boundary.
//
// File names are read as browsers and curl write them: the quoted value up to the next quote,
// without backslash escapes (a Windows path keeps its backslashes), or `filename*` in
// RFC 5987's UTF-8 form, which wins when both are given.

#include <cstddef>
#include <functional>
#include <string>

namespace plumb::service {

struct MultipartPart {
  std::string name;      ///< The form field (`name=`).
  std::string filename;  ///< As sent, not checked; "" when the part names no file.
};

class MultipartReader {
 public:
  static constexpr std::size_t kMaxPartHeaderBytes = 8 << 10;

  /// `onPart` is called when a part's headers are in; `onData` with its content, in pieces.
  /// Either returning false stops the reader (then `failed()`).
  MultipartReader(std::string boundary, std::function<bool(const MultipartPart&)> onPart,
                  std::function<bool(const char*, std::size_t)> onData);

  /// The boundary a Content-Type header declares ("" when it is not multipart/form-data or
  /// names no valid boundary).
  static std::string boundaryOf(const std::string& contentType);

  /// Reads the next bytes of the body; false once the reader has stopped (a callback said
  /// so, or the body is malformed: then `error()` says how).
  bool consume(const char* data, std::size_t size);
  /// Whether the body has ended as a multipart body must: with the closing boundary.
  bool complete() const { return state_ == State::Done; }
  bool failed() const { return state_ == State::Failed; }
  /// Why the body is malformed ("" when it is not, or a callback stopped the reader).
  const std::string& error() const { return error_; }
  /// Parts whose headers were read.
  int parts() const { return parts_; }

 private:
  enum class State { Preamble, AfterDelimiter, Headers, Content, Done, Failed };

  bool step();  // one move of the state machine on pending_; false when it needs more bytes
  bool preamble();
  bool afterDelimiter();
  bool headers();
  bool content();
  bool fail(const std::string& why);

  std::string delimiter_;  // "\r\n--" + boundary
  std::function<bool(const MultipartPart&)> onPart_;
  std::function<bool(const char*, std::size_t)> onData_;
  std::string pending_ = "\r\n";  // the first delimiter may open the body without a CRLF
  State state_ = State::Preamble;
  std::string error_;
  int parts_ = 0;
};

}  // namespace plumb::service
