#include "planners/mdp/policy_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/digest.hpp"
#include "core/error.hpp"

namespace uavca {
namespace fs = std::filesystem;
namespace {

// Little-endian whatever the host: bytes are assembled by shifts.
class Writer {
 public:
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void f64(double v) { put(std::bit_cast<std::uint64_t>(v), 8); }
  void bytes(std::string_view s) { out_.append(s); }
  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  void put(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(char(std::uint8_t(v >> (8 * i))));
  }
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view bytes, std::string_view source) : in_(bytes), source_(source) {}
  std::uint16_t u16() { return std::uint16_t(get(2)); }
  std::uint32_t u32() { return std::uint32_t(get(4)); }
  std::uint64_t u64() { return get(8); }
  double f64() { return std::bit_cast<double>(get(8)); }
  std::string_view bytes(std::size_t n) {
    need(n);
    const std::string_view s = in_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  [[nodiscard]] std::size_t position() const { return pos_; }
  [[nodiscard]] std::size_t left() const { return in_.size() - pos_; }
  void need(std::size_t n) const {
    if (left() < n) fail("truncated (" + std::to_string(in_.size()) + " bytes)");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("MDP policy file '" + std::string(source_) + "': " + what);
  }

 private:
  std::uint64_t get(int n) {
    need(std::size_t(n));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t(std::uint8_t(in_[pos_ + i])) << (8 * i);
    pos_ += std::size_t(n);
    return v;
  }
  std::string_view in_;
  std::string_view source_;
  std::size_t pos_ = 0;
};

// The exact value, for a message: format_number's 10 digits could print two values alike.
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string encode_policy(const Policy& policy) {
  const EncounterModel& model = policy.model();
  Writer w;
  w.bytes(kPolicyMagic);
  w.u32(kPolicyFormatVersion);
  const auto params = model_values(policy.params());
  w.u32(std::uint32_t(params.size()));
  for (const auto& [name, value] : params) {
    w.u16(std::uint16_t(name.size()));
    w.bytes(name);
    w.f64(value);
  }
  w.u32(std::uint32_t(model.nodes_per_side()));
  w.u32(std::uint32_t(model.heading_bins()));
  w.u64(model.state_count());
  w.u32(std::uint32_t(policy.solve_info().iterations));
  w.f64(policy.solve_info().residual);
  for (const double v : policy.values()) w.f64(v);
  w.u64(fnv1a(w.str()));
  return w.str();
}

Policy decode_policy(std::string_view bytes, const MdpParams& expected, std::string_view source) {
  Reader r(bytes, source);
  if (bytes.size() < kPolicyMagic.size() || bytes.substr(0, kPolicyMagic.size()) != kPolicyMagic) {
    r.fail("not an MDP policy file (wrong magic, expected \"" + std::string(kPolicyMagic) + "\")");
  }
  (void)r.bytes(kPolicyMagic.size());
  const std::uint32_t version = r.u32();
  if (version != kPolicyFormatVersion) {
    r.fail("format version " + std::to_string(version) + ", this uavca reads version " +
           std::to_string(kPolicyFormatVersion));
  }
  const std::uint32_t count = r.u32();
  std::vector<std::pair<std::string, double>> stored;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint16_t length = r.u16();
    std::string name(r.bytes(length));
    stored.emplace_back(std::move(name), r.f64());
  }
  const std::uint32_t nodes = r.u32();
  const std::uint32_t bins = r.u32();
  const std::uint64_t states = r.u64();
  PolicySolveInfo info;
  info.iterations = int(r.u32());
  info.residual = r.f64();
  if (states != std::uint64_t(nodes) * nodes * bins) {
    r.fail("state count " + std::to_string(states) + " is not " + std::to_string(nodes) + " x " +
           std::to_string(nodes) + " x " + std::to_string(bins));
  }
  // The table and the checksum: the size is known before reading them.
  if (r.left() / 8 < states + 1) r.fail("truncated (" + std::to_string(bytes.size()) + " bytes)");
  if (r.left() != (states + 1) * 8) {
    r.fail(std::to_string(r.left() - (states + 1) * 8) + " trailing bytes");
  }
  std::vector<double> values(states);
  for (double& v : values) v = r.f64();
  const std::size_t body = r.position();
  if (r.u64() != fnv1a(bytes.substr(0, body))) r.fail("corrupt (checksum mismatch)");

  // The model parameters: every difference, named.
  std::string differences;
  const auto add = [&](const std::string& what) {
    differences += differences.empty() ? "" : "; ";
    differences += what;
  };
  const auto wanted = model_values(expected);
  // Plain loop variables, not structured bindings: clang 14 (the sanitizer and fuzz builds)
  // cannot capture a binding in a lambda.
  for (const auto& want : wanted) {
    const auto& name = want.first;
    const auto it =
        std::find_if(stored.begin(), stored.end(), [&](const auto& s) { return s.first == name; });
    if (it == stored.end()) {
      add(std::string(name) + " missing");
    } else if (std::bit_cast<std::uint64_t>(it->second) !=
               std::bit_cast<std::uint64_t>(want.second)) {
      add(std::string(name) + " is " + exact(it->second) + " in the file, " + exact(want.second) +
          " in the planner");
    }
  }
  for (const auto& have : stored) {
    const auto& name = have.first;
    const bool known =
        std::any_of(wanted.begin(), wanted.end(), [&](const auto& w) { return w.first == name; });
    if (!known) add("unknown parameter " + name + "=" + exact(have.second));
  }
  if (!differences.empty()) r.fail("solved with other model parameters: " + differences);

  const EncounterModel model(expected);
  if (std::uint32_t(model.nodes_per_side()) != nodes ||
      std::uint32_t(model.heading_bins()) != bins) {
    r.fail("grid " + std::to_string(nodes) + " x " + std::to_string(nodes) + " x " +
           std::to_string(bins) + " does not match its parameters");
  }
  return Policy(expected, std::move(values), info);
}

void write_policy_file(const fs::path& path, const Policy& policy) {
  write_file_atomically(path, encode_policy(policy));
}

Policy read_policy_file(const fs::path& path, const MdpParams& expected) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read MDP policy file '" + path.string() + "'");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return decode_policy(bytes, expected, path.string());
}

std::string policy_cache_name(const MdpParams& params) {
  Writer w;
  w.u32(kPolicyFormatVersion);
  for (const auto& [name, value] : model_values(params)) {
    w.bytes(name);
    w.f64(value);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "mdp-v%u-%016llx.policy", unsigned(kPolicyFormatVersion),
                static_cast<unsigned long long>(fnv1a(w.str())));
  return buf;
}

std::optional<fs::path> policy_cache_dir(const EnvironmentLookup& lookup) {
  const auto env = [&](const char* name) -> std::optional<fs::path> {
    const char* v = lookup(name);
    if (v == nullptr || *v == '\0') return std::nullopt;
    return fs::path(v);
  };
  if (auto dir = env("UAVCA_CACHE_DIR")) return dir;
  if (auto dir = env("XDG_CACHE_HOME")) return *dir / "uavca";
  if (auto dir = env("HOME")) return *dir / ".cache" / "uavca";
  return std::nullopt;
}

LoadedPolicy load_or_solve_policy(const MdpParams& params,
                                  const std::optional<fs::path>& cache_dir) {
  params.validate();
  LoadedPolicy out;
  if (cache_dir) {
    out.path = *cache_dir / policy_cache_name(params);
    std::error_code ec;
    if (fs::exists(*out.path, ec)) {
      try {
        out.policy = std::make_shared<const Policy>(read_policy_file(*out.path, params));
        out.source = PolicySource::kCache;
        return out;
      } catch (const InputError&) {
        out.source = PolicySource::kReSolved;  // corrupt or stale: replaced below
      }
    }
  }
  out.policy = std::make_shared<const Policy>(solve_policy(params));
  if (out.path) {
    std::error_code ec;
    fs::create_directories(*cache_dir, ec);
    try {
      write_policy_file(*out.path, *out.policy);
      out.written = true;
    } catch (const InputError&) {
      // Not fatal: the run goes on with the policy in memory.
    }
  }
  return out;
}

}  // namespace uavca
