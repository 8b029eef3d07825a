#include "coif/core/result.h"

namespace coif {

std::string_view to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::BadInput: return "bad input";
    case ErrorKind::NotFound: return "not found";
    case ErrorKind::Io: return "i/o error";
    case ErrorKind::Cancelled: return "cancelled";
    case ErrorKind::Internal: return "internal error";
  }
  return "error";
}

Error& Error::prepend(std::string_view context) {
  message = std::string(context) + ": " + message;
  return *this;
}

Error bad_input(std::string message) { return {ErrorKind::BadInput, std::move(message)}; }
Error not_found(std::string message) { return {ErrorKind::NotFound, std::move(message)}; }
Error io_error(std::string message) { return {ErrorKind::Io, std::move(message)}; }
Error internal_error(std::string message) { return {ErrorKind::Internal, std::move(message)}; }
Error cancelled(std::string message) { return {ErrorKind::Cancelled, std::move(message)}; }

}  // namespace coif
