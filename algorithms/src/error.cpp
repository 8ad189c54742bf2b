// InputError and the names of the error codes.
#include "shadelab/error.h"

namespace shadelab {

std::string_view to_string(ErrorCode code) {
    switch (code) {
        case ErrorCode::MissingFile:
            return "missing-file";
        case ErrorCode::ParseError:
            return "parse-error";
        case ErrorCode::UnknownKey:
            return "unknown-key";
        case ErrorCode::MissingKey:
            return "missing-key";
        case ErrorCode::WrongType:
            return "wrong-type";
        case ErrorCode::OutOfRange:
            return "out-of-range";
        case ErrorCode::BadReference:
            return "bad-reference";
        case ErrorCode::UnsupportedVersion:
            return "unsupported-version";
        case ErrorCode::BadGeometry:
            return "bad-geometry";
        case ErrorCode::LimitExceeded:
            return "limit-exceeded";
        case ErrorCode::Truncated:
            return "truncated";
        case ErrorCode::Corrupt:
            return "corrupt";
        case ErrorCode::BadArgument:
            return "bad-argument";
    }
    return "unknown-error";
}

static std::string join(const std::string& place, const std::string& message) {
    return place.empty() ? message : place + ": " + message;
}

InputError::InputError(ErrorCode code, std::string place, std::string message)
    : std::runtime_error(join(place, message)),
      code_(code),
      place_(std::move(place)),
      message_(std::move(message)) {}

}  // namespace shadelab
