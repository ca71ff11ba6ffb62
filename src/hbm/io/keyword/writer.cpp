#include "hbm/io/keyword/writer.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "hbm/core/atomic_file.hpp"

namespace hbm::keyword {

namespace {

// A short number text on the stack: the writer formats millions of fields (hbm build
// m50 --mesh-size 3 writes 540 MB), so no field allocates.
struct Digits {
  char data[48];
  int size = 0;
  std::string_view view() const { return {data, static_cast<std::size_t>(size)}; }
};

// printf "%.{precision}g" (general) or "%.{precision - 1}e" (scientific).
Digits printf_text(double value, int precision, bool exponent) {
  Digits d;
  const auto format = exponent ? std::chars_format::scientific : std::chars_format::general;
  const int digits = exponent ? precision - 1 : precision;
  d.size = static_cast<int>(std::to_chars(d.data, d.data + sizeof d.data, value, format, digits).ptr - d.data);
  return d;
}

// The exponent shortened, "1.5e-04" -> "1.5e-4" (LS-DYNA reads any exponent width), or a
// point added to an integer, "12" -> "12.".
Digits compact(Digits d) {
  const std::string_view text = d.view();
  const std::size_t e = text.find('e');
  if (e != std::string_view::npos) {
    std::size_t p = e + 1;
    const bool negative = text[p] == '-';
    if (text[p] == '-' || text[p] == '+') ++p;
    while (p + 1 < text.size() && text[p] == '0') ++p;
    char* out = d.data + e + 1;
    if (negative) *out++ = '-';
    for (char c : text.substr(p)) *out++ = c;
    d.size = static_cast<int>(out - d.data);
  } else if (text.find('.') == std::string_view::npos) {
    d.data[d.size++] = '.';
  }
  return d;
}

// "0.25" -> ".25", "-0.25" -> "-.25"; other texts as they are.
Digits without_leading_zero(Digits d) {
  const int at = d.data[0] == '-' ? 1 : 0;
  if (d.size > at + 1 && d.data[at] == '0' && d.data[at + 1] == '.') {
    std::memmove(d.data + at, d.data + at + 1, static_cast<std::size_t>(d.size - at - 1));
    --d.size;
  }
  return d;
}

void append_right(std::string& out, std::string_view text, int width) {
  if (static_cast<int>(text.size()) < width) out.append(static_cast<std::size_t>(width) - text.size(), ' ');
  out.append(text);
}

// The most significant digits that fit (see format_real): precision 17 down to 1, at each
// the plain text, the exponent text and the bare plain text, the first that fits.
void append_real(std::string& out, double value, int width) {
  if (value == 0.0) return append_right(out, "0.0", width);
  if (!std::isfinite(value)) return append_right(out, fmt::format("{}", value), width);
  const int sign = value < 0 ? 1 : 0;
  for (int precision = 17; precision >= 1; --precision) {
    const Digits general = printf_text(value, precision, false);
    const Digits plain = compact(general);
    if (plain.size <= width) return append_right(out, plain.view(), width);
    // The exponent text has the sign, the digits, a point after the first, 'e' and an
    // exponent digit: at most precisions it is too long, known without formatting it.
    if (sign + precision + (precision > 1 ? 1 : 0) + 2 <= width) {
      const Digits exponent = compact(printf_text(value, precision, true));
      if (exponent.size <= width) return append_right(out, exponent.view(), width);
    }
    // "0.351312696" does not fit 10 columns but ".351312696" does, with all its digits.
    const Digits bare = without_leading_zero(general);
    if (bare.view().find('e') == std::string_view::npos && bare.size <= width)
      return append_right(out, bare.view(), width);
  }
  throw std::runtime_error(fmt::format("{} does not fit a {}-column field", value, width));
}

void append_field(std::string& line, const Keyword& kw, const Card& card, std::size_t index) {
  const FieldSpec& field = card.spec->fields[index];
  const Value& v = kw.values[card.first + index];
  if (v.blank) {
    line.append(static_cast<std::size_t>(field.width), ' ');
    return;
  }
  switch (field.type) {
    case FieldType::Text: {
      const std::string& text = kw.texts[v.text];
      const bool last = index + 1 == card.spec->fields.size();
      if (static_cast<int>(text.size()) > field.width && !last)
        throw std::runtime_error(fmt::format("*{} field {}: '{}' is longer than {} columns", kw.name, field.name,
                                             text, field.width));
      line += text;
      if (!last && static_cast<int>(text.size()) < field.width)
        line.append(static_cast<std::size_t>(field.width) - text.size(), ' ');
      return;
    }
    case FieldType::Int: {
      const auto number = static_cast<long long>(v.number);
      char digits[24];
      const auto size = static_cast<std::size_t>(std::to_chars(digits, digits + sizeof digits, number).ptr - digits);
      if (static_cast<int>(size) > field.width)
        throw std::runtime_error(
            fmt::format("*{} field {}: {} does not fit {} columns", kw.name, field.name, number, field.width));
      return append_right(line, std::string_view(digits, size), field.width);
    }
    case FieldType::Real: return append_real(line, v.number, field.width);
  }
}

std::string field_comment(const CardSpec& spec) {
  std::string line = "$#";
  int column = 2;
  int end = 0;
  for (const FieldSpec& f : spec.fields) {
    end += f.width;
    const std::string name(f.name.substr(0, static_cast<std::size_t>(std::max(1, f.width - 1))));
    std::string label = f.type == FieldType::Text && &f == &spec.fields.back() ? " " + name : name;
    const int pad = end - column - static_cast<int>(label.size());
    if (pad > 0) line.append(static_cast<std::size_t>(pad), ' ');
    line += label;
    column = static_cast<int>(line.size());
  }
  return line;
}

// The keyword's text is built in `text` and handed to the stream a block at a time.
void append_keyword(const Keyword& kw, std::string& text, std::ostream& out, bool field_comments) {
  constexpr std::size_t kBlock = 1 << 20;
  text += '*';
  text += kw.name;
  text += '\n';
  if (!kw.spec) {
    for (const std::string& line : kw.raw) {
      text += line;
      text += '\n';
    }
    return;
  }
  const CardSpec* previous = nullptr;
  for (const Card& card : kw.cards) {
    if (field_comments && card.spec != previous) {
      text += field_comment(*card.spec);
      text += '\n';
    }
    previous = card.spec;
    const std::size_t start = text.size();
    for (std::size_t i = 0; i < card.spec->fields.size(); ++i) append_field(text, kw, card, i);
    std::size_t end = text.size();
    while (end > start && text[end - 1] == ' ') --end;
    text.resize(end);
    text += '\n';
    if (text.size() >= kBlock) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
}

}  // namespace

std::string format_real(double value, int width) {
  std::string text;
  append_real(text, value, width);
  return text;
}

void write_keyword(const Keyword& kw, std::ostream& out, bool field_comments) {
  std::string text;
  append_keyword(kw, text, out, field_comments);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void write_deck(const Deck& deck, std::ostream& out, const WriteOptions& options) {
  std::string text;
  if (options.keyword_line) {
    text += "*KEYWORD\n";
    if (!deck.title.empty()) text += "*TITLE\n" + deck.title + '\n';
  }
  for (const Keyword& kw : deck.keywords) append_keyword(kw, text, out, options.field_comments);
  if (options.end_line) text += "*END\n";
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void write_deck(const Deck& deck, const std::filesystem::path& path, const WriteOptions& options) {
  // Straight into the file: a 300 MB deck is not held twice in memory.
  AtomicFile file(path, std::ios::binary);
  write_deck(deck, file.stream(), options);
  file.commit();
}

}  // namespace hbm::keyword
