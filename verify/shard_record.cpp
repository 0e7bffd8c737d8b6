#include "verify/shard_record.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "reports/report_dir.hpp"
#include "text/utf8.hpp"
#include "verify/config_diff.hpp"
#include "verify/input_limits.hpp"
#include "verify/provenance.hpp"
#include "verify/requirements.hpp"
#include "verify/run_verify.hpp"
#include "verify/sha256.hpp"

namespace dpcheck::verify {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "dpcheck-shard/2";
// Every field of a record but the format and the digests, in the order they are checked.
constexpr const char* kFields[] = {"shard",        "tool_version",  "git_commit",
                                   "git_dirty",    "config_source", "config_canonical",
                                   "command_line", "units_planned", "units"};

// A name from the file in a one-line message: printable, short.
std::string quoted(const std::string& s) {
  return "'" + text::printable_text(s.size() > 80 ? s.substr(0, 77) + "..." : s) + "'";
}

// A field's digest covers its JSON text; a unit's, its result text.
std::string field_digest(const json& v) { return sha256_hex(v.dump()); }

json digests(const json& record) {
  json d = json::object();
  for (const char* f : kFields)
    if (std::string_view(f) != "units") d[f] = field_digest(record.at(f));
  json units = json::object();
  for (const auto& [key, result] : record.at("units").items())
    units[key] = sha256_hex(result.get<std::string>());
  d["units"] = units;
  return d;
}

[[noreturn]] void changed(const std::string& file, const std::string& what) {
  throw std::invalid_argument(file + ": " + what +
                              " does not match its SHA-256 digest: the record was changed or "
                              "corrupted after dpcheck verify wrote it; accepted: shard records "
                              "as dpcheck verify --shard wrote them");
}

// Refuses a record whose fields or units do not match the digests written with them.
void check_digests(const json& j, const std::string& file) {
  for (const auto& [key, v] : j.items())
    if (key != "format" && key != "sha256" &&
        std::none_of(std::begin(kFields), std::end(kFields),
                     [&](const char* f) { return key == f; }))
      throw std::invalid_argument(file + ": unknown field " + quoted(key) +
                                  "; accepted: a shard record as dpcheck verify --shard wrote it");
  const json want = digests(j);
  const json& have = j.at("sha256");
  for (const char* f : kFields)
    if (std::string_view(f) != "units" && have.value(f, json()) != want.at(f))
      changed(file, std::string("field '") + f + "'");
  const json& units = have.at("units");
  for (const auto& [key, digest] : want.at("units").items())
    if (units.value(key, json()) != digest) changed(file, "unit " + quoted(key));
  if (units.size() != want.at("units").size()) changed(file, "field 'sha256.units'");
}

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
  j["sha256"] = digests(j);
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
    check_digests(j, file);
    ShardRecord r;
    r.file = file;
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

void write_shard_file(const std::filesystem::path& file, const std::string& text) {
  reports::write_file_durably(file, text);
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

namespace {

std::string where(const ShardRecord& s) {
  return s.file.empty() ? "shard " + s.shard.text() : s.file;
}

// Every unit of every shard is one of the plan's, in the shard that owns it, and a result
// some run could have computed (UnitPlan::fault).
void check_units(const std::vector<ShardRecord>& shards, const Config& config) {
  const UnitPlan plan = plan_units(config, requirements(), run_registry(config.candidate));
  const ShardRecord& first = shards.front();
  if (first.units_planned != plan.keys.size())
    throw std::invalid_argument(where(first) + ": field 'units_planned' is " +
                                std::to_string(first.units_planned) + ", its configuration plans " +
                                std::to_string(plan.keys.size()) +
                                " units; accepted: shard records as dpcheck verify --shard wrote "
                                "them");
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < plan.keys.size(); ++i) index.emplace(plan.keys[i], i);
  for (const ShardRecord& s : shards)
    for (const auto& [key, result] : s.units) {
      const auto bad = [&](const std::string& why) {
        return std::invalid_argument(where(s) + ": unit " + quoted(key) + ": " + why +
                                     "; accepted: shard records as dpcheck verify --shard wrote "
                                     "them");
      };
      const auto it = index.find(key);
      if (it == index.end()) throw bad("not a unit of this run's plan");
      if (!s.shard.owns(it->second))
        throw bad("belongs to shard " + std::to_string(it->second % s.shard.count) + "/" +
                  std::to_string(s.shard.count) + ", not " + s.shard.text());
      if (const std::string f = plan.fault(it->second, result); !f.empty())
        throw bad(text::printable_text(f));
    }
}

}  // namespace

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
    if (s.config_canonical != first.config_canonical) {
      const auto d = first_config_difference(first.config_canonical, s.config_canonical);
      if (!d) throw differs("configurations", first.config_source, s.config_source);
      throw std::invalid_argument("shard records from different configurations: " + d->field +
                                  " is " + d->a + " in " + where(first) + " and " + d->b + " in " +
                                  where(s) + "; accepted: the N shards of one verify run");
    }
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
  m.config = parse_config(first.config_canonical, "shard " + first.shard.text() + " configuration");
  check_units(shards, m.config);
  if (m.units.size() != first.units_planned)
    throw std::invalid_argument("the shards hold " + std::to_string(m.units.size()) + " of " +
                                std::to_string(first.units_planned) + " planned units");
  m.config_source = first.config_source;
  m.command_line = first.command_line;
  return m;
}

}  // namespace dpcheck::verify
