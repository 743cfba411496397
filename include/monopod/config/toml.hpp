// Reading TOML config files (toml11 3.x, <toml.hpp>) into reflected parameter sets, and
// load_config() for FILE.toml or FILE.json. toml11 costs about 15 s of compile time per
// translation unit, so a program includes this header in one translation unit only (the
// CLI: apps/monopod/config_file.cpp); writing TOML needs only <monopod/config/json.hpp>.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <toml.hpp>

#include <monopod/config/json.hpp>

namespace monopod::params {

namespace detail {
inline std::string toml_where(const std::string& file, const toml::value& v) {
  const auto line = v.location().line();
  return line > 0 && v.location().file_name() != "unknown file" ? file + ":" + std::to_string(line) : file;
}
inline void read_toml(const toml::value& table, const std::string& prefix, const std::string& file,
                      std::vector<ConfigEntry>& out) {
  for (const auto& [key, value] : table.as_table()) {
    const std::string name = join(prefix, key);
    if (value.is_table()) {
      read_toml(value, name, file, out);
      continue;
    }
    Scalar s;
    if (value.is_boolean()) s = value.as_boolean();
    else if (value.is_integer()) s = static_cast<std::int64_t>(value.as_integer());
    else if (value.is_floating()) s = static_cast<double>(value.as_floating());
    else if (value.is_string()) s = value.as_string().str;
    else s = toml::format(value);
    out.push_back({name, s, toml_where(file, value)});
  }
}
}  // namespace detail

// The entries of TOML text (tables are nested sets); `file` names it in messages. A syntax
// error -> one line "a.toml:3: invalid line format".
inline std::vector<ConfigEntry> read_toml(const std::string& text, const std::string& file) {
  detail::check_toml_limits(text, file);
  toml::value root;
  try {
    std::istringstream in(text);
    root = toml::parse(in, file);
  } catch (const toml::exception& e) {
    // toml11's message spans several lines (a code excerpt): keep its first line.
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    if (what.rfind("[error] ", 0) == 0) what = what.substr(8);
    if (what.rfind("toml::", 0) == 0 && what.find(": ") != std::string::npos) what = what.substr(what.find(": ") + 2);
    throw std::invalid_argument(file + ":" + std::to_string(e.location().line()) + ": " + what);
  }
  std::vector<ConfigEntry> out;
  detail::read_toml(root, "", file, out);
  return out;
}

// Reads TOML text into p; the result is not validated.
template <Reflected T>
void from_toml(T& p, const std::string& text, const std::string& file, Spelling* spelling = nullptr) {
  apply_entries(p, read_toml(text, file), spelling);
}

// The entries of FILE.toml or FILE.json (by extension). Every error is one
// std::invalid_argument line naming the file.
inline std::vector<ConfigEntry> read_config_file(const std::filesystem::path& file) {
  const std::string name = file.string();
  const auto ext = file.extension().string();
  if (ext != ".toml" && ext != ".json")
    throw std::invalid_argument("config file " + user_text(name) + " should end in .toml or .json");
  // A folder, a device (/dev/zero, through a symlink too) or a pipe is refused before it is read.
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(st)) throw std::invalid_argument("cannot read config file " + user_text(name) + ": it does not exist");
  if (std::filesystem::is_directory(st))
    throw std::invalid_argument("config file " + user_text(name) + " is a folder, should be a file");
  if (!std::filesystem::is_regular_file(st))
    throw std::invalid_argument("config file " + user_text(name) + " is not a regular file (a device or a pipe), should be a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read config file " + user_text(name));
  // At most one byte past the limit is read, whatever the file holds.
  std::string text(max_config_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw std::invalid_argument("cannot read config file " + user_text(name));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return ext == ".toml" ? read_toml(text, name) : read_json_text(text, name);
}

// Reads FILE.toml or FILE.json into p; the result is not validated.
template <Reflected T>
void load_config(T& p, const std::filesystem::path& file, Spelling* spelling = nullptr) {
  apply_entries(p, read_config_file(file), spelling);
}

}  // namespace monopod::params
