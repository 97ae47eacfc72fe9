#include "bags/bag_structure.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace armsight::bags {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::uint32_t kMaxChunk = 1u << 30;  // 1 GiB uncompressed: beyond is corrupt, not data

enum Op : std::uint8_t {
  kMessage = 2,
  kBagHeader = 3,
  kIndex = 4,
  kChunk = 5,
  kChunkInfo = 6,
  kConnection = 7
};

struct Corrupt : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::uint32_t U32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);  // bags are little-endian, as x86 and ARM
  return v;
}
std::uint64_t U64(const char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

/// A record's header fields (name -> value bytes).
using Fields = std::map<std::string, std::string>;

Fields ParseFields(const char* p, std::uint32_t size, std::uint64_t at) {
  Fields f;
  std::uint32_t i = 0;
  while (i < size) {
    if (size - i < 4)
      throw Corrupt("a header field length cut short at byte " + std::to_string(at + i));
    const std::uint32_t n = U32(p + i);
    i += 4;
    if (n > size - i)
      throw Corrupt("a header field longer than its header at byte " + std::to_string(at + i));
    const char* eq = static_cast<const char*>(std::memchr(p + i, '=', n));
    if (!eq) throw Corrupt("a header field without '=' at byte " + std::to_string(at + i));
    f[std::string(p + i, eq)] = std::string(eq + 1, p + i + n);
    i += n;
  }
  return f;
}

std::uint8_t OpOf(const Fields& f, std::uint64_t at) {
  const auto it = f.find("op");
  if (it == f.end() || it->second.size() != 1)
    throw Corrupt("a record without an op at byte " + std::to_string(at));
  return static_cast<std::uint8_t>(it->second[0]);
}

/// A fixed-size field as an integer.
std::uint64_t Field(const Fields& f, const char* name, size_t bytes, std::uint64_t at) {
  const auto it = f.find(name);
  if (it == f.end() || it->second.size() != bytes) {
    throw Corrupt(std::string("a record without a ") + std::to_string(bytes) + "-byte '" + name +
                  "' at byte " + std::to_string(at));
  }
  return bytes == 4 ? U32(it->second.data()) : U64(it->second.data());
}

/// One record of a buffer: header fields and where its data is.
struct Record {
  Fields fields;
  std::uint64_t data_at = 0;  ///< offset of the data in the buffer
  std::uint32_t data_size = 0;
  std::uint64_t end = 0;  ///< offset after the record
};

/// Parses the record at `at` of `buf` (size `size`); `base` is buf's offset in the file.
Record ReadRecord(const char* buf, std::uint64_t size, std::uint64_t at, std::uint64_t base) {
  Record r;
  if (size - at < 4) throw Corrupt("a record cut short at byte " + std::to_string(base + at));
  const std::uint32_t h = U32(buf + at);
  if (h > size - at - 4)
    throw Corrupt("a record header longer than the rest at byte " + std::to_string(base + at));
  r.fields = ParseFields(buf + at + 4, h, base + at + 4);
  const std::uint64_t d = at + 4 + h;
  if (size - d < 4)
    throw Corrupt("a record's data length cut short at byte " + std::to_string(base + d));
  r.data_size = U32(buf + d);
  if (r.data_size > size - d - 4)
    throw Corrupt("a record's data longer than the rest at byte " + std::to_string(base + d));
  r.data_at = d + 4;
  r.end = r.data_at + r.data_size;
  return r;
}

/// The records of one chunk: start offset -> connection of every message data record.
std::map<std::uint32_t, std::uint32_t> ChunkMessages(const std::string& chunk,
                                                     std::uint64_t file_at,
                                                     std::set<std::uint32_t>& connections) {
  std::map<std::uint32_t, std::uint32_t> messages;
  std::uint64_t at = 0;
  while (at < chunk.size()) {
    const Record r = ReadRecord(chunk.data(), chunk.size(), at, file_at);
    const std::uint8_t op = OpOf(r.fields, file_at + at);
    if (op == kMessage) {
      messages[static_cast<std::uint32_t>(at)] =
          static_cast<std::uint32_t>(Field(r.fields, "conn", 4, file_at + at));
      Field(r.fields, "time", 8, file_at + at);
    } else if (op == kConnection) {
      connections.insert(static_cast<std::uint32_t>(Field(r.fields, "conn", 4, file_at + at)));
      ParseFields(chunk.data() + r.data_at, r.data_size,
                  file_at + r.data_at);  // the connection header
    } else {
      throw Corrupt("a record of op " + std::to_string(op) + " inside a chunk at byte " +
                    std::to_string(file_at + at));
    }
    at = r.end;
  }
  return messages;
}

std::string Decompress(const std::string& compression, std::string data, std::uint32_t size,
                       std::uint64_t at) {
  if (size > kMaxChunk)
    throw Corrupt("a chunk of " + std::to_string(size) + " bytes at byte " + std::to_string(at));
  if (compression == "none") {
    if (data.size() != size)
      throw Corrupt("an uncompressed chunk whose size field differs from its data at byte " +
                    std::to_string(at));
    return data;
  }
  std::string out(size, '\0');
  unsigned int n = size;
  int rc = 0;
  if (compression == "lz4") {
    rc = roslz4_buffToBuffDecompress(data.data(), static_cast<unsigned int>(data.size()),
                                     out.data(), &n);
    if (rc != ROSLZ4_OK)
      throw Corrupt("an lz4 chunk that does not decompress at byte " + std::to_string(at));
  } else if (compression == "bz2") {
    rc = BZ2_bzBuffToBuffDecompress(out.data(), &n, data.data(),
                                    static_cast<unsigned int>(data.size()), 0, 0);
    if (rc != BZ_OK)
      throw Corrupt("a bz2 chunk that does not decompress at byte " + std::to_string(at));
  } else {
    throw Corrupt("a chunk compressed with unknown '" + compression + "' at byte " +
                  std::to_string(at));
  }
  if (n != size)
    throw Corrupt("a chunk whose size field differs from its data at byte " + std::to_string(at));
  return out;
}

// Long (over ~80 lines) on purpose: checks the bag's records in file order; each check names the
// offset it fails at.
void Check(std::ifstream& in, std::uint64_t file_size) {
  char magic[kMagicSize];
  if (file_size < kMagicSize || !in.read(magic, kMagicSize) ||
      std::memcmp(magic, kMagic, kMagicSize) != 0) {
    throw Corrupt("no '#ROSBAG V2.0' at its start");
  }
  // Top-level records, read one at a time: a record's header and data are at most the file.
  std::map<std::uint64_t, std::uint8_t> records;  // start -> op
  std::map<std::uint64_t, std::map<std::uint32_t, std::uint32_t>>
      chunk_messages;  // chunk start -> messages
  std::set<std::uint32_t> connections;
  std::uint64_t index_pos = 0, conn_count = 0, chunk_count = 0;
  std::uint64_t last_chunk = 0;
  bool have_chunk = false, have_header = false;
  std::uint64_t at = kMagicSize;
  std::string buf;
  while (at < file_size) {
    // The record's header.
    char len[4];
    if (file_size - at < 4 || !in.seekg(static_cast<std::streamoff>(at)) || !in.read(len, 4)) {
      throw Corrupt("a record cut short at byte " + std::to_string(at));
    }
    const std::uint32_t h = U32(len);
    if (h > file_size - at - 4)
      throw Corrupt("a record header longer than the file at byte " + std::to_string(at));
    buf.resize(h);
    in.read(buf.data(), h);
    const Fields f = ParseFields(buf.data(), h, at + 4);
    const std::uint8_t op = OpOf(f, at);
    const std::uint64_t d = at + 4 + h;
    if (file_size - d < 4 || !in.read(len, 4))
      throw Corrupt("a record's data length cut short at byte " + std::to_string(d));
    const std::uint32_t n = U32(len);
    if (n > file_size - d - 4)
      throw Corrupt("a record's data longer than the file at byte " + std::to_string(d));
    records[at] = op;
    if (op == kBagHeader) {
      if (at != kMagicSize) throw Corrupt("a second bag header at byte " + std::to_string(at));
      index_pos = Field(f, "index_pos", 8, at);
      conn_count = Field(f, "conn_count", 4, at);
      chunk_count = Field(f, "chunk_count", 4, at);
      have_header = true;
    } else if (!have_header) {
      throw Corrupt("no bag header at byte " + std::to_string(kMagicSize));
    } else if (op == kChunk) {
      std::string data(n, '\0');
      in.read(data.data(), n);
      const auto c = f.find("compression");
      if (c == f.end()) throw Corrupt("a chunk without compression at byte " + std::to_string(at));
      const std::string chunk = Decompress(c->second, std::move(data),
                                           static_cast<std::uint32_t>(Field(f, "size", 4, at)), at);
      chunk_messages[at] = ChunkMessages(chunk, d + 4, connections);
      last_chunk = at;
      have_chunk = true;
    } else if (op == kIndex) {
      // count x (time 8, offset 4) into the chunk just before.
      const std::uint64_t count = Field(f, "count", 4, at);
      const std::uint32_t conn = static_cast<std::uint32_t>(Field(f, "conn", 4, at));
      if (Field(f, "ver", 4, at) != 1)
        throw Corrupt("an index record of another version at byte " + std::to_string(at));
      if (!have_chunk)
        throw Corrupt("an index record before any chunk at byte " + std::to_string(at));
      if (count * 12 != n)
        throw Corrupt("an index record whose count differs from its data at byte " +
                      std::to_string(at));
      std::string data(n, '\0');
      in.read(data.data(), n);
      const auto& messages = chunk_messages[last_chunk];
      for (std::uint64_t k = 0; k < count; ++k) {
        const std::uint32_t offset = U32(data.data() + k * 12 + 8);
        const auto m = messages.find(offset);
        if (m == messages.end() || m->second != conn) {
          throw Corrupt("an index entry pointing at no message of its connection at byte " +
                        std::to_string(d + 4 + k * 12));
        }
      }
    } else if (op == kConnection) {
      connections.insert(static_cast<std::uint32_t>(Field(f, "conn", 4, at)));
      std::string data(n, '\0');
      in.read(data.data(), n);
      ParseFields(data.data(), n, d + 4);
    } else if (op == kChunkInfo) {
      if (Field(f, "ver", 4, at) != 1)
        throw Corrupt("a chunk info record of another version at byte " + std::to_string(at));
      const std::uint64_t pos = Field(f, "chunk_pos", 8, at);
      Field(f, "start_time", 8, at);
      Field(f, "end_time", 8, at);
      const std::uint64_t count = Field(f, "count", 4, at);
      if (!chunk_messages.count(pos))
        throw Corrupt("a chunk info pointing at no chunk at byte " + std::to_string(at));
      if (count * 8 != n)
        throw Corrupt("a chunk info whose count differs from its data at byte " +
                      std::to_string(at));
    } else if (op != kMessage) {
      throw Corrupt("a record of unknown op " + std::to_string(op) + " at byte " +
                    std::to_string(at));
    }
    if (!in) throw Corrupt("a read failed at byte " + std::to_string(at));
    at = d + 4 + n;
  }
  if (!have_header) throw Corrupt("no bag header");
  if (index_pos == 0) return;  // never closed: rosbag says so
  // rosbag reads conn_count connection records, then chunk_count chunk infos, from index_pos.
  auto it = records.find(index_pos);
  if (it == records.end())
    throw Corrupt("an index position " + std::to_string(index_pos) + " at no record");
  for (std::uint64_t k = 0; k < conn_count + chunk_count; ++k, ++it) {
    const std::uint8_t want = k < conn_count ? kConnection : kChunkInfo;
    if (it == records.end() || it->second != want) {
      throw Corrupt(
          "fewer connection or chunk info records after the index position than the bag header "
          "counts");
    }
  }
  for (const auto& [chunk, messages] : chunk_messages) {
    for (const auto& [offset, conn] : messages) {
      if (!connections.count(conn))
        throw Corrupt("a message of unknown connection " + std::to_string(conn));
    }
  }
}

}  // namespace

void CheckBagStructure(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error("bag " + path + ": cannot open it");
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  try {
    Check(in, size);
  } catch (const Corrupt& e) {
    throw std::runtime_error(
        "bag " + path + ": truncated, corrupt or not a ROS 1 bag (" + e.what() +
        "); a recording that was cut short may be repaired with `rosbag reindex`");
  }
}

}  // namespace armsight::bags
