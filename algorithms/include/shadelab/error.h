// The one exception type for bad input from outside (files, flags, UI fields), with a named
// error code so tests can ask *which* error happened.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace shadelab {

enum class ErrorCode {
    MissingFile,         // a file named by the user or a scene does not exist / cannot be read
    ParseError,          // the text is not valid JSON / OBJ / trace syntax
    UnknownKey,          // a JSON object holds a key the format does not define
    MissingKey,          // a required key is absent
    WrongType,           // a value has the wrong JSON type
    OutOfRange,          // a number outside its allowed range, or NaN / inf
    BadReference,        // an index or name that refers to nothing (material, vertex)
    UnsupportedVersion,  // a file's format version is newer (or older) than this build reads
    BadGeometry,         // degenerate or non-finite geometry that cannot be used at all
    LimitExceeded,       // a size limit (vertices, pixels, trace bytes) was hit
    Truncated,           // a binary file ends early
    Corrupt,             // a binary file's contents contradict themselves
    BadArgument,         // a command-line or API argument is invalid
};

// Short, stable name of a code ("out-of-range"), for messages and tests.
std::string_view to_string(ErrorCode code);

// Bad input. what() reads like a compiler diagnostic: "place: message".
class InputError : public std::runtime_error {
public:
    InputError(ErrorCode code, std::string place, std::string message);

    ErrorCode code() const { return code_; }
    const std::string& place() const { return place_; }      // "scenes/a.json: /objects/2/radius"
    const std::string& message() const { return message_; }  // "expected a number > 0, got -1"

private:
    ErrorCode code_;
    std::string place_;
    std::string message_;
};

}  // namespace shadelab
