#include "runtime/base/table.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <ostream>
#include <set>

#include <fmt/format.h>

#include "runtime/base/units.h"
#include "runtime/io/output_file.h"
#include "runtime/io/signed_zero.h"

namespace vsl::base {
namespace {

bool IsOneOf(const std::string& s, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (s == n) return true;
  return false;
}

// The shortest decimal that reads back to the same double, spelt exactly as fmt's "{}" spells it
// (fixed notation for a first digit at 10^-4 to 10^15, else d.ddde±XX with at least two
// exponent digits; no ".0" on an integer). fmt's own writer for "{}" took about 500
// instructions a number, four fifths of them laying out the digits through its general
// formatting machinery: a time series of 20 columns spent 12 M instructions there. The digits
// are fmt's, from Jeon's Dragonbox (2020, "Dragonbox: A New Floating-Point Binary-to-Decimal
// Conversion Algorithm"), which fmt exports; only the layout is done here, and table_test
// compares it with fmt::format("{}") on a million doubles. `v` is finite and not zero.
void AppendShortest(double v, std::string* out) {
  char buf[32];  // at most "-" + 17 digits + "." + "e-308"
  char* w = buf;
  if (std::signbit(v)) {
    *w++ = '-';
    v = -v;
  }
  const auto decimal = fmt::detail::dragonbox::to_decimal(v);
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  char digits[20];
  int first = 20;  // digits[first, 20) is the significand in decimal
  for (uint64_t s = decimal.significand;;) {
    if (s < 10) {
      digits[--first] = static_cast<char>('0' + s);
      break;
    }
    const unsigned pair = static_cast<unsigned>(s % 100);
    s /= 100;
    first -= 2;
    std::memcpy(digits + first, kPairs + 2 * pair, 2);
    if (s == 0) break;
  }
  const char* d = digits + first;
  const int n = 20 - first;
  const int exponent = decimal.exponent + n - 1;  // of the first digit
  if (exponent < -4 || exponent >= 16) {
    *w++ = d[0];
    if (n > 1) {
      *w++ = '.';
      std::memcpy(w, d + 1, n - 1);
      w += n - 1;
    }
    *w++ = 'e';
    *w++ = exponent < 0 ? '-' : '+';
    const int e = std::abs(exponent);
    if (e >= 100) *w++ = static_cast<char>('0' + e / 100);
    std::memcpy(w, kPairs + 2 * (e % 100), 2);
    w += 2;
  } else if (exponent < 0) {  // 0.000ddd
    *w++ = '0';
    *w++ = '.';
    std::memset(w, '0', -exponent - 1);
    w += -exponent - 1;
    std::memcpy(w, d, n);
    w += n;
  } else if (exponent >= n - 1) {  // ddd000
    std::memcpy(w, d, n);
    w += n;
    std::memset(w, '0', exponent - (n - 1));
    w += exponent - (n - 1);
  } else {  // dd.ddd
    std::memcpy(w, d, exponent + 1);
    w += exponent + 1;
    *w++ = '.';
    std::memcpy(w, d + exponent + 1, n - exponent - 1);
    w += n - exponent - 1;
  }
  out->append(buf, w - buf);
}

std::string CsvHeader(const Table& table) {
  std::string line;
  for (size_t j = 0; j < table.columns.size(); ++j) {
    if (j) line += ',';
    line += table.columns[j].Header();
  }
  return line + '\n';
}

void AppendCsvRow(const Table& table, const std::vector<double>& row, const CsvFormat& format,
                  std::string* line) {
  for (size_t j = 0; j < row.size(); ++j) {
    if (j) *line += ',';
    AppendCsvNumber(row[j] * table.columns[j].factor, format, line);
  }
  *line += '\n';
}

// The header and the rows, line by line, to `write` (which returns false to stop): a long
// series is never held as one string.
template <class Write>
void WriteCsvLines(const Table& table, const CsvFormat& format, Write&& write) {
  if (!write(CsvHeader(table))) return;
  std::string line;
  for (const auto& row : table.rows) {
    line.clear();
    AppendCsvRow(table, row, format, &line);
    if (!write(line)) return;
  }
}

std::string JsonString(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\u{:04x}", c);
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace

std::string Column::Header() const {
  if (unit.empty()) return name;
  std::string u;
  for (char c : unit) {
    if (c == '/') u += '_';
    else if (c == '^' || c == '*' || c == ' ') continue;
    else u += c;
  }
  return name + "_" + u;
}

Column ColumnFor(const std::string& v) {
  if (v == "t") return {v, "s", 1.0};
  if (IsOneOf(v, {"x", "y", "z"})) return {v, "m", 1.0};
  if (IsOneOf(v, {"phi", "theta", "psi", "leeway"})) return {v, "deg", kRadToDeg};
  if (IsOneOf(v, {"u", "v", "w", "vs"})) return {v, "m/s", 1.0};
  if (IsOneOf(v, {"p", "q", "r"})) return {v, "deg/s", kRadToDeg};
  if (IsOneOf(v, {"udot", "vdot", "wdot"})) return {v, "m/s^2", 1.0};
  if (IsOneOf(v, {"pdot", "qdot", "rdot"})) return {v, "deg/s^2", kRadToDeg};
  if (IsOneOf(v, {"F_X", "F_Y", "F_Z"})) return {v, "N", 1.0};
  if (IsOneOf(v, {"M_X", "M_Y", "M_Z"})) return {v, "N*m", 1.0};
  // The runtime does not know the unit of a control or environment input; the value is the one
  // given to the force model, which by the project's convention is SI.
  return {v, "SI", 1.0};
}

bool Table::IsValid(std::string* error) const {
  std::set<std::string> headers;
  for (const auto& c : columns) {
    if (!headers.insert(c.Header()).second) {
      if (error) *error = fmt::format("The table has two columns named '{}'.", c.Header());
      return false;
    }
    if (!std::isfinite(c.factor)) {
      if (error) *error = fmt::format("Column '{}' has a non-finite unit factor.", c.Header());
      return false;
    }
  }
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].size() != columns.size()) {
      if (error)
        *error = fmt::format("Row {} has {} values but the table has {} columns.", i,
                             rows[i].size(), columns.size());
      return false;
    }
  return true;
}

int Table::ColumnIndex(std::string_view header) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i].Header() == header) return static_cast<int>(i);
  return -1;
}

double Table::At(size_t row, std::string_view header) const {
  const int c = ColumnIndex(header);
  if (c < 0 || row >= rows.size()) return std::numeric_limits<double>::quiet_NaN();
  return rows[row][c];
}

std::vector<double> Table::ColumnValues(std::string_view header) const {
  std::vector<double> out;
  const int c = ColumnIndex(header);
  if (c < 0) return out;
  for (const auto& r : rows) out.push_back(r[c]);
  return out;
}

void AppendCsvNumber(double v, const CsvFormat& format, std::string* out) {
  if (!std::isfinite(v)) {
    switch (format.non_finite) {
      case CsvFormat::NonFinite::kEmpty: return;
      case CsvFormat::NonFinite::kNan: *out += "nan"; return;
      case CsvFormat::NonFinite::kNanInf: break;
    }
    *out += std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
    return;
  }
  // Formatted in place: a string per cell was a sixth of the cost of writing a long series.
  // Ten significant digits by std::to_chars, which is printf's %.10g by its definition and
  // costs a fifth of fmt's "{:.10g}" (1270 instructions a number; the same text for 15
  // million random, rounded and edge-case values).
  if (format.digits == CsvFormat::Digits::kSignificant10) {
    char text[32];
    auto end = std::to_chars(text, text + sizeof text, io::PlainZero(v), std::chars_format::general, 10).ptr;
    out->append(text, end);
  } else if (v == 0)
    *out += '0';  // either sign
  else
    AppendShortest(v, out);
}

std::string FormatCsvNumber(double v, const CsvFormat& format) {
  std::string out;
  AppendCsvNumber(v, format, &out);
  return out;
}

std::string TableToCsv(const Table& table, const CsvFormat& format) {
  std::string out;
  WriteCsvLines(table, format, [&](const std::string& line) {
    out += line;
    return true;
  });
  return out;
}

bool WriteCsv(const Table& table, std::ostream& out, std::string* error, const CsvFormat& format) {
  if (!table.IsValid(error)) return false;
  WriteCsvLines(table, format, [&](const std::string& line) { return static_cast<bool>(out << line); });
  if (!out) {
    if (error) *error = "Writing the CSV table failed (the output stream reported an error).";
    return false;
  }
  return true;
}

bool WriteCsv(const Table& table, io::OutputFile* out, std::string* error,
              const CsvFormat& format) {
  if (!table.IsValid(error)) return false;
  WriteCsvLines(table, format, [&](const std::string& line) { return out->Write(line); });
  return out->Commit(error);
}

bool WriteCsvFile(const Table& table, const std::string& path, std::string* error,
                  const CsvFormat& format) {
  if (!table.IsValid(error)) return false;
  io::OutputFile out;
  return out.Open(path, error) && WriteCsv(table, &out, error, format);
}

nlohmann::json TableToJson(const Table& table) {
  nlohmann::json j;
  j["columns"] = nlohmann::json::array();
  for (const auto& c : table.columns)
    j["columns"].push_back({{"name", c.name}, {"unit", c.unit}, {"header", c.Header()}});
  j["rows"] = nlohmann::json::array();
  for (const auto& row : table.rows) {
    nlohmann::json r = nlohmann::json::array();
    for (size_t k = 0; k < row.size(); ++k) {
      const double v = row[k] * (k < table.columns.size() ? table.columns[k].factor : 1.0);
      // JSON has no NaN; null keeps the row aligned with the columns.
      if (std::isfinite(v)) r.push_back(io::PlainZero(v));
      else r.push_back(nullptr);
    }
    j["rows"].push_back(std::move(r));
  }
  return j;
}

bool WriteJsonFile(const Table& table, const std::string& path, std::string* error) {
  if (!table.IsValid(error)) return false;
  return io::WriteFile(path, TableToJson(table).dump(1) + '\n', error);
}

std::string TableToJsonRecords(const Table& table) {
  constexpr CsvFormat kTenDigits = {CsvFormat::Digits::kSignificant10, CsvFormat::NonFinite::kEmpty};
  std::string out = "[";
  for (size_t r = 0; r < table.rows.size(); ++r) {
    out += r ? ",\n  {" : "\n  {";
    for (size_t c = 0; c < table.columns.size(); ++c) {
      if (c) out += ", ";
      const double v = table.rows[r][c] * table.columns[c].factor;
      out += JsonString(table.columns[c].Header()) + ": " +
             (std::isfinite(v) ? FormatCsvNumber(v, kTenDigits) : "null");
    }
    out += "}";
  }
  out += table.rows.empty() ? "]\n" : "\n]\n";
  return out;
}

}  // namespace vsl::base
