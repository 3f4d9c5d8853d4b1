// Checkpoints: the checksum, the payload layout, and a file that is
// truncated, flipped, of another version or of another case is refused.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "fdem/core/checksum.hpp"
#include "fdem/core/error.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/io/checkpoint.hpp"
#include "support/run_fdem.hpp"

namespace {

namespace fs = std::filesystem;

// The FNV-1a 64 test vectors of Fowler, Noll and Vo's reference suite.
TEST(Checksum, MatchesTheFnv1aReferenceVectors) {
  EXPECT_EQ(fdem::fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fdem::fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fdem::fnv1a64("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(fdem::fnv1a64("bar", fdem::fnv1a64("foo")), fdem::fnv1a64("foobar"));
}

TEST(BinaryStream, ReadsBackWhatWasWrittenAndRefusesShortData) {
  fdem::BinaryWriter w;
  w.put(uint64_t(7));
  w.put(std::vector<double>{1.5, -2.0, 1e-300});
  w.put(std::string("case"));
  w.put(true);
  const std::string written = w.bytes();
  fdem::BinaryReader r(written, "x.bin");
  EXPECT_EQ(r.get<uint64_t>(), 7u);
  std::vector<double> v;
  r.get(v, 3, "values");
  EXPECT_EQ(v, (std::vector<double>{1.5, -2.0, 1e-300}));
  EXPECT_EQ(r.get_string(), "case");
  EXPECT_TRUE(r.get<bool>());
  EXPECT_NO_THROW(r.finish());
  EXPECT_THROW(r.get<double>(), fdem::InputError);

  // An array of the wrong length names what it holds and the file.
  fdem::BinaryReader wrong(written, "x.bin");
  wrong.get<uint64_t>();
  try {
    wrong.get(v, 4, "displacement values");
    FAIL() << "a 3-element array read as 4";
  } catch (const fdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.bin: holds 3 displacement values where this case has 4"),
              std::string::npos)
        << e.what();
  }
  // A length larger than the rest of the data is refused before allocating.
  fdem::BinaryWriter huge;
  huge.put(uint64_t(1) << 60);
  const std::string huge_bytes = huge.bytes();
  fdem::BinaryReader h(huge_bytes, "x.bin");
  EXPECT_THROW(h.get(v), fdem::InputError);
}

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fdem::test::scratch_dir("fdem_checkpoint_file");
    fs::create_directories(dir_);
    path_ = (dir_ / "checkpoint.bin").string();
    fdem::write_checkpoint(path_, 42, writer_of(payload_));
    bytes_ = fdem::test::read(path_);
  }
  /// A writer holding exactly `bytes`.
  static fdem::BinaryWriter writer_of(const std::string& bytes) {
    fdem::BinaryWriter w;
    for (const char c : bytes) w.put(c);
    return w;
  }
  void rewrite(const std::string& bytes) { std::ofstream(path_, std::ios::binary) << bytes; }
  /// The message of read_checkpoint's refusal ("" when it accepts the file).
  std::string refusal(uint64_t fingerprint = 42) {
    try {
      fdem::read_checkpoint(path_, fingerprint);
    } catch (const fdem::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path_ + ": checkpoint refused: ", 0), 0u) << e.what();
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::string path_, bytes_;
  const std::string payload_ = std::string(1000, 'x') + "state";
};

TEST_F(CheckpointFile, AnIntactFileReadsBack) {
  EXPECT_EQ(bytes_.size(), payload_.size() + 40);  // 32-byte header, 8-byte checksum
  EXPECT_FALSE(fs::exists(path_ + ".tmp"));
  const fdem::Checkpoint k = fdem::read_checkpoint(path_, 42);
  EXPECT_EQ(k.fingerprint, 42u);
  EXPECT_EQ(k.payload, payload_);
}

// A payload of several of the writer's pieces is written piece by piece:
// the file is the one a single buffer would give, checksum included.
TEST_F(CheckpointFile, APayloadOfManyPiecesIsTheOneBufferFile) {
  std::string big(2 * fdem::BinaryWriter::kPieceBytes + 12345, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = char((i * 2654435761u) >> 13);
  fdem::BinaryWriter w;
  w.put(uint64_t(7));
  w.put(big);  // its length, then its bytes: across three pieces
  ASSERT_EQ(w.pieces().size(), 3u);
  EXPECT_EQ(w.pieces()[0].size(), fdem::BinaryWriter::kPieceBytes);
  EXPECT_EQ(w.size(), 16 + big.size());
  const std::string whole = w.bytes();
  ASSERT_EQ(whole.size(), w.size());
  EXPECT_EQ(whole.substr(16), big);

  fdem::write_checkpoint(path_, 42, w);
  const std::string file = fdem::test::read(path_);
  ASSERT_EQ(file.size(), whole.size() + 40);
  EXPECT_EQ(file.substr(32, whole.size()), whole);
  uint64_t sum = 0;
  std::memcpy(&sum, file.data() + file.size() - 8, 8);
  EXPECT_EQ(sum, fdem::fnv1a64(std::string_view(file).substr(0, file.size() - 8)));
  const fdem::Checkpoint k = fdem::read_checkpoint(path_, 42);
  EXPECT_EQ(k.payload, whole);
}

TEST_F(CheckpointFile, TruncatedIsRefused) {
  for (std::size_t keep : {std::size_t(0), std::size_t(20), bytes_.size() / 2, bytes_.size() - 1}) {
    rewrite(bytes_.substr(0, keep));
    EXPECT_NE(refusal(), "") << keep;
  }
  rewrite(bytes_.substr(0, bytes_.size() / 2));
  EXPECT_NE(refusal().find("truncated"), std::string::npos);
  rewrite(bytes_ + "more");
  EXPECT_NE(refusal().find("overlong"), std::string::npos);
}

TEST_F(CheckpointFile, EveryFlippedBitIsRefused) {
  // Every bit of the version, fingerprint and length fields, and a spread
  // of bits through the payload and the checksum.
  for (std::size_t byte = 8; byte < bytes_.size(); byte += (byte < 32 ? 1 : 97))
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = bytes_;
      flipped[byte] = char(flipped[byte] ^ (1 << bit));
      rewrite(flipped);
      EXPECT_NE(refusal(), "") << "byte " << byte << " bit " << bit;
    }
  std::string flipped = bytes_;
  flipped[500] = char(flipped[500] ^ 4);
  rewrite(flipped);
  EXPECT_NE(refusal().find("checksum mismatch"), std::string::npos);
}

TEST_F(CheckpointFile, AnotherCaseOrNoCheckpointIsRefused) {
  EXPECT_NE(refusal(43).find("another case"), std::string::npos);
  rewrite("name = \"not a checkpoint\"\n");
  EXPECT_NE(refusal().find("not an fdem checkpoint"), std::string::npos);
  fs::remove(path_);
  EXPECT_THROW(fdem::read_checkpoint(path_, 42), fdem::InputError);
}

}  // namespace
