#include "fdem/io/checkpoint.hpp"

#include <cstring>
#include <string_view>
#include <vector>

#include "fdem/core/checksum.hpp"
#include "fdem/core/error.hpp"
#include "fdem/io/atomic_file.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/io/input_file.hpp"

namespace fdem {

namespace {

constexpr char kMagic[8] = {'F', 'D', 'E', 'M', 'C', 'K', 'P', 'T'};
/// Magic, version, reserved, fingerprint, payload length.
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;

template <typename T>
T at(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

}  // namespace

uint64_t checkpoint_fingerprint(const std::string& resolved_toml) {
  return fnv1a64(resolved_toml);
}

std::size_t write_checkpoint(const std::string& path, uint64_t fingerprint,
                             const BinaryWriter& payload) {
  BinaryWriter w;
  for (char c : kMagic) w.put(c);
  w.put(kCheckpointVersion);
  w.put(uint32_t(0));
  w.put(fingerprint);
  w.put(uint64_t(payload.size()));
  // The header, the payload's pieces and the checksum of all of them,
  // written in turn: the payload (u, v and v_prev of every node and the
  // probes' histories, 24 MB at a million elements) is never copied into
  // one buffer (docs/performance.md, "Memory").
  const std::string header = w.bytes();
  std::vector<std::string_view> file{header};
  uint64_t sum = fnv1a64(header);
  for (const std::string& piece : payload.pieces()) {
    file.push_back(piece);
    sum = fnv1a64(piece, sum);
  }
  file.push_back(std::string_view(reinterpret_cast<const char*>(&sum), sizeof sum));
  write_file_atomic(path, file);
  return header.size() + payload.size() + sizeof sum;
}

Checkpoint read_checkpoint(const std::string& path, uint64_t fingerprint) {
  const std::string bytes = read_input_file(path, "checkpoint", kMaxCheckpointBytes);
  const auto refuse = [&](const std::string& why) -> InputError {
    return InputError(path + ": checkpoint refused: " + why);
  };
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw refuse("not an fdem checkpoint (no FDEMCKPT header)");
  if (bytes.size() < kHeaderBytes + 8)
    throw refuse("truncated (" + std::to_string(bytes.size()) + " bytes)");
  const uint64_t length = at<uint64_t>(bytes, 24);
  if (length != bytes.size() - kHeaderBytes - 8)
    throw refuse("truncated or overlong: the header announces " + std::to_string(length) +
                 " bytes of state, the file holds " +
                 std::to_string(bytes.size() - kHeaderBytes - 8));
  const std::size_t body = bytes.size() - 8;
  if (fnv1a64(std::string_view(bytes).substr(0, body)) != at<uint64_t>(bytes, body))
    throw refuse("checksum mismatch: the file is corrupt");
  const uint32_t version = at<uint32_t>(bytes, 8);
  if (version != kCheckpointVersion)
    throw refuse("format version " + std::to_string(version) + ", this fdem reads version " +
                 std::to_string(kCheckpointVersion));
  Checkpoint c;
  c.fingerprint = at<uint64_t>(bytes, 16);
  if (c.fingerprint != fingerprint)
    throw refuse("it was written for another case (its case fingerprint differs from "
                 "case.resolved.toml's)");
  c.payload = bytes.substr(kHeaderBytes, length);
  return c;
}

}  // namespace fdem
