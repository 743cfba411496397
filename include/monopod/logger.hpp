// A preallocated logger of named signals, written to CSV after the run, and a log of the
// hybrid runner's events (EventLog, at the end).
//
// Logger<Sigs...> reserves `capacity` rows at construction; record(bus) copies the
// listed signals out of any bus that carries them (a missing one is a compile-time
// "missing signal" naming the logger) and never allocates. When full it counts the rows
// it had to drop instead of growing. write_csv() runs after the loop.
// Columns: one per component, named with its unit, "q2 [m]", from the signal's declared
// parts (monopod::part_of in signal.hpp); a component without declared parts is the tag's
// label (with _0, _1, ... for vector signals) in the tag's unit.
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <monopod/bus.hpp>

namespace monopod::sim {

// A number as a CSV field: empty when it does not apply (NaN, an infinity: an estimate a
// variant does not have, a figure of a plan that was not made), never "nan" or "inf". Every
// CSV a run writes formats its numbers through it: `out << CsvField{x}` (the stream's
// precision holds). docs/architecture.md, "CSV files".
struct CsvField {
  double value;
};
inline std::ostream& operator<<(std::ostream& out, CsvField f) {
  if (std::isfinite(f.value)) out << f.value;
  return out;
}

// Writes a file whole or not at all: `write(std::ostream&)` fills PATH.partial, which is
// renamed to PATH only when every byte reached the disk, so a file under its real name is
// never a truncated one (a full disk, a killed run). Throws naming the path on failure and
// removes the partial file.
template <class Writer>
void write_whole_file(const std::filesystem::path& path, Writer&& write) {
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw std::runtime_error("cannot open " + partial.string() + " for writing");
    write(static_cast<std::ostream&>(out));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw std::runtime_error("write failed (disk full?): " + path.string());
    }
  }
  std::filesystem::rename(partial, path);
}

template <Signal... Sigs>
class Logger {
 public:
  static constexpr int width = (Sigs::size + ... + 0);

  explicit Logger(std::size_t capacity_rows) : capacity_{capacity_rows} {
    if (capacity_rows == 0) throw std::invalid_argument("capacity_rows = 0, should be >= 1");
    data_.assign(capacity_rows * static_cast<std::size_t>(width), 0.0);
  }

  // Appends one row. Returns false (and counts a dropped row) when the log is full.
  template <class Bus>
  bool record(const Bus& b) noexcept {
    if (rows_ == capacity_) {
      ++dropped_;
      return false;
    }
    double* row = data_.data() + rows_ * static_cast<std::size_t>(width);
    int col = 0;
    (copy_into<Sigs>(get<Sigs>(b), row, col), ...);
    ++rows_;
    return true;
  }

  std::size_t rows() const noexcept { return rows_; }
  std::size_t capacity() const noexcept { return capacity_; }
  std::size_t dropped() const noexcept { return dropped_; }
  void clear() noexcept { rows_ = 0; dropped_ = 0; }
  double at(std::size_t row, int col) const { return data_.at(row * width + static_cast<std::size_t>(col)); }

  // Column index of a signal's first component.
  template <class Sig>
  static constexpr int column_of() {
    int col = 0;
    bool found = false;
    ((found = found || std::is_same_v<typename Sigs::tag, typename Sig::tag>, col += found ? 0 : Sigs::size), ...);
    return found ? col : -1;
  }
  template <class Sig>
  double value(std::size_t row, int component = 0) const {
    static_assert(column_of<Sig>() >= 0, "monopod: the logger does not record this signal");
    return at(row, column_of<Sig>() + component);
  }

  static std::vector<std::string> column_names() {
    std::vector<std::string> names;
    (append_names<Sigs>(names), ...);
    return names;
  }

  void write_csv(const std::string& path) const {
    write_whole_file(path, [&](std::ostream& out) {
      const auto names = column_names();
      for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
      out << '\n';
      out.precision(12);
      for (std::size_t r = 0; r < rows_; ++r) {
        for (int c = 0; c < width; ++c) out << (c ? "," : "") << CsvField{at(r, c)};
        out << '\n';
      }
    });
  }

 private:
  template <class Sig, class V>
  static void copy_into(const V& v, double* row, int& col) noexcept {
    if constexpr (std::is_enum_v<V>) {
      row[col++] = static_cast<double>(static_cast<std::underlying_type_t<V>>(v));
    } else if constexpr (std::is_arithmetic_v<V>) {
      row[col++] = static_cast<double>(v);
    } else {
      for (int i = 0; i < Sig::size; ++i) row[col++] = static_cast<double>(v(i));
    }
  }
  template <class Sig>
  static void append_names(std::vector<std::string>& names) {
    constexpr bool declared = declares_parts<Sig>;
    for (int i = 0; i < Sig::size; ++i) {
      const part p = part_of<Sig>(i);
      std::string name = p.name;
      if (!declared && Sig::size > 1) {  // appended piece by piece: "_" + to_string(i) makes GCC 12
        name += '_';                      // warn falsely (-Wrestrict)
        name += std::to_string(i);
      }
      name += " [";
      name += p.unit;
      name += ']';
      names.push_back(std::move(name));
    }
  }

  std::size_t capacity_;
  std::size_t rows_ = 0;
  std::size_t dropped_ = 0;
  std::vector<double> data_;
};

// EventLog<Vector>: the events a hybrid run reported (see hybrid.hpp), preallocated like the
// Logger. Pass it as the observer's on_event target (or call record() from one). Columns
// of write_csv(path, state): t [s], guard, name, mode_before, mode_after, then the plant's
// state before and after the reset, NAME_before [UNIT] and NAME_after [UNIT] for each of
// `state` (a plant's state_columns(), e.g. robots::ContactPlant::state_columns()).
template <class Vector>
class EventLog {
 public:
  explicit EventLog(std::size_t capacity) : capacity_{capacity} {
    if (capacity == 0) throw std::invalid_argument("capacity = 0, should be >= 1");
    events_.reserve(capacity);
  }
  template <class E>
  bool record(const E& e) noexcept {
    if (events_.size() == capacity_) {
      ++dropped_;
      return false;
    }
    events_.push_back(Entry{e.t, e.guard, e.name, e.mode_before, e.mode_after, e.x_before, e.x_after});
    return true;
  }
  struct Entry {
    double t;
    int guard;
    const char* name;
    int mode_before, mode_after;
    Vector x_before, x_after;
  };
  const std::vector<Entry>& entries() const noexcept { return events_; }
  std::size_t size() const noexcept { return events_.size(); }
  std::size_t dropped() const noexcept { return dropped_; }
  void clear() noexcept {
    events_.clear();
    dropped_ = 0;
  }
  // Times of the events called `name`, in order.
  std::vector<double> times(std::string_view name) const {
    std::vector<double> t;
    for (const auto& e : events_)
      if (name == e.name) t.push_back(e.t);
    return t;
  }

  void write_csv(const std::string& path, const std::vector<column>& state) const {
    if (state.size() != static_cast<std::size_t>(Vector::SizeAtCompileTime))
      throw std::invalid_argument("EventLog::write_csv: " + std::to_string(state.size()) +
                                  " state columns named, should be " + std::to_string(Vector::SizeAtCompileTime) +
                                  " (the plant's state size)");
    write_whole_file(path, [&](std::ostream& out) {
      out << "t [s],guard [-],name [-],mode_before [-],mode_after [-]";
      for (const auto& c : state) out << ',' << c.name << "_before [" << c.unit << ']';
      for (const auto& c : state) out << ',' << c.name << "_after [" << c.unit << ']';
      out << '\n';
      out.precision(17);
      for (const auto& e : events_) {
        out << e.t << ',' << e.guard << ',' << e.name << ',' << e.mode_before << ',' << e.mode_after;
        for (int i = 0; i < Vector::SizeAtCompileTime; ++i) out << ',' << CsvField{double(e.x_before(i))};
        for (int i = 0; i < Vector::SizeAtCompileTime; ++i) out << ',' << CsvField{double(e.x_after(i))};
        out << '\n';
      }
    });
  }

 private:
  std::size_t capacity_;
  std::size_t dropped_ = 0;
  std::vector<Entry> events_;
};

}  // namespace monopod::sim
