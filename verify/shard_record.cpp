#include "verify/shard_record.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "verify/input_limits.hpp"
#include "verify/provenance.hpp"

namespace dpcheck::verify {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "dpcheck-shard/1";

}  // namespace

std::string shard_file_name(const distribute::Shard& s) {
  return "shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".json";
}

std::string encode(const ShardRecord& r) {
  json j;
  j["format"] = kFormat;
  j["shard"] = r.shard.text();
  j["tool_version"] = r.tool_version;
  j["git_commit"] = r.git_commit;
  j["git_dirty"] = r.git_dirty;
  j["config_source"] = r.config_source;
  j["config_canonical"] = r.config_canonical;
  j["command_line"] = r.command_line;
  j["units_planned"] = r.units_planned;
  j["units"] = r.units;
  return j.dump(1) + "\n";
}

ShardRecord decode_shard(const std::string& text, const std::string& file) {
  if (const int line = json_too_deep_line(text))
    throw std::invalid_argument(excerpt(file) + ": not a dpcheck shard record: line " +
                                std::to_string(line) + ": nested deeper than " +
                                std::to_string(kMaxJsonDepth) + " levels; accepted: at most " +
                                std::to_string(kMaxJsonDepth));
  try {
    const json j = json::parse(text);
    if (!j.is_object() || j.value("format", "") != kFormat)
      throw std::invalid_argument(file + ": not a dpcheck shard record (format " + kFormat + ")");
    ShardRecord r;
    r.shard = distribute::parse_shard(j.at("shard").get<std::string>());
    r.tool_version = j.at("tool_version").get<std::string>();
    r.git_commit = j.at("git_commit").get<std::string>();
    r.git_dirty = j.at("git_dirty").get<bool>();
    r.config_source = j.at("config_source").get<std::string>();
    r.config_canonical = j.at("config_canonical").get<std::string>();
    r.command_line = j.at("command_line").get<std::string>();
    r.units_planned = j.at("units_planned").get<std::size_t>();
    r.units = j.at("units").get<UnitResults>();
    return r;
  } catch (const json::exception& e) {
    throw std::invalid_argument(excerpt(file) +
                                ": not a dpcheck shard record: " + clip_message(e.what()));
  }
}

ShardRecord read_shard(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  fs::path file = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    int found = 0;
    for (const auto& d : fs::directory_iterator(path, ec)) {
      const std::string n = d.path().filename().string();
      if (n.rfind("shard-", 0) == 0 && d.path().extension() == ".json") {
        file = d.path();
        ++found;
      }
    }
    if (found != 1)
      throw std::invalid_argument(path.string() + ": holds " + std::to_string(found) +
                                  " shard records (shard-I-of-N.json); accepted: exactly one");
  }
  return decode_shard(read_bounded_file(file, kMaxShardBytes,
                                        "a shard directory or shard file written by dpcheck "
                                        "verify --shard I/N, at most 256 MiB"),
                      file.string());
}

MergedShards merge_shards(const std::vector<ShardRecord>& shards) {
  if (shards.empty()) throw std::invalid_argument("no shard records given");
  const ShardRecord& first = shards.front();
  const BuildInfo here = build_info();
  auto differs = [&](const std::string& what, const std::string& a, const std::string& b) {
    return std::invalid_argument("shard records from different " + what + ": '" + a + "' and '" +
                                 b + "'; accepted: the N shards of one verify run");
  };
  if (first.git_commit != here.git_commit || first.git_dirty != here.git_dirty ||
      first.tool_version != here.tool_version)
    throw std::invalid_argument("shard records from commit " + first.git_commit +
                                (first.git_dirty ? " (dirty)" : "") + ", this dpcheck is " +
                                here.git_commit + (here.git_dirty ? " (dirty)" : "") +
                                "; accepted: shards written by this build");
  std::vector<int> seen(static_cast<std::size_t>(first.shard.count), 0);
  MergedShards m;
  for (const ShardRecord& s : shards) {
    if (s.shard.count != first.shard.count)
      throw differs("shard counts", first.shard.text(), s.shard.text());
    if (s.git_commit != first.git_commit || s.git_dirty != first.git_dirty)
      throw differs("commits", first.git_commit, s.git_commit);
    if (s.config_canonical != first.config_canonical)
      throw differs("configurations (or seeds)", first.config_source, s.config_source);
    if (s.command_line != first.command_line)
      throw differs("command lines", first.command_line, s.command_line);
    if (s.units_planned != first.units_planned)
      throw differs("plans", std::to_string(first.units_planned), std::to_string(s.units_planned));
    if (seen[static_cast<std::size_t>(s.shard.index)]++)
      throw std::invalid_argument("shard " + s.shard.text() +
                                  " given twice; accepted: each of the N shards once");
    for (const auto& [k, v] : s.units) m.units.emplace(k, v);
  }
  std::string missing;
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw std::invalid_argument("shard(s) " + missing + " of " + std::to_string(first.shard.count) +
                                " missing; accepted: each of the N shards once");
  if (m.units.size() != first.units_planned)
    throw std::invalid_argument("the shards hold " + std::to_string(m.units.size()) + " of " +
                                std::to_string(first.units_planned) + " planned units");
  m.config = parse_config(first.config_canonical, "shard " + first.shard.text() + " configuration");
  m.config_source = first.config_source;
  m.command_line = first.command_line;
  return m;
}

}  // namespace dpcheck::verify
