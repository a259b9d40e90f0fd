#include "qshape/filters/fit/frequency_data.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::filters::fit {

namespace {

std::string trim(const std::string& s) {
  auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

enum class Columns { re_im, mag_phase };

// Parses a full field as a double; NaN/inf are reported as such.
double parse_number(const std::string& field, const std::string& column, const std::string& where) {
  if (field.empty())
    throw std::invalid_argument(where + ": empty value in column '" + column + "'");
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  // The end of the whole field, not the first NUL: "1\0x" is not a number.
  if (end == field.c_str() || end != field.c_str() + field.size())
    throw std::invalid_argument(where + ": cannot parse '" + field + "' in column '" + column +
                                "'");
  if (std::isnan(v)) throw std::invalid_argument(where + ": NaN in column '" + column + "'");
  if (!std::isfinite(v))
    throw std::invalid_argument(where + ": non-finite value in column '" + column + "'");
  return v;
}

void check_sample_time(double sample_time) {
  if (!std::isfinite(sample_time) || sample_time <= 0.0)
    throw std::invalid_argument("sample_time must be finite and > 0");
}

}  // namespace

std::string FrequencyResponseData::location(int k) const {
  if (!source_lines.empty() && k >= 0 && k < static_cast<int>(source_lines.size()))
    return source + ":" + std::to_string(source_lines[static_cast<std::size_t>(k)]);
  return "point " + std::to_string(k);
}

void FrequencyResponseData::validate() const {
  check_sample_time(sample_time);
  if (frequency_hz.size() != response.size())
    throw std::invalid_argument("frequency_hz and response must have the same size");
  if (frequency_hz.size() == 0) throw std::invalid_argument("frequency_hz: no data points");
  const double nyquist = nyquist_hz();
  for (int k = 0; k < size(); ++k) {
    const double f = frequency_hz[k];
    if (!std::isfinite(f))
      throw std::invalid_argument(location(k) + ": frequency_hz[" + std::to_string(k) +
                                  "] is not finite");
    if (f < 0.0)
      throw std::invalid_argument(location(k) + ": frequency_hz[" + std::to_string(k) +
                                  "] is negative");
    if (f > nyquist * (1.0 + 1e-12))
      throw std::invalid_argument(
          location(k) + ": frequency_hz[" + std::to_string(k) + "] = " + std::to_string(f) +
          " Hz is above the Nyquist frequency " + std::to_string(nyquist) + " Hz");
    if (k > 0 && !(f > frequency_hz[k - 1]))
      throw std::invalid_argument(location(k) + ": frequency_hz[" + std::to_string(k) +
                                  "] is not increasing (" + std::to_string(f) + " after " +
                                  std::to_string(frequency_hz[k - 1]) + ")");
    if (!std::isfinite(response[k].real()) || !std::isfinite(response[k].imag()))
      throw std::invalid_argument(location(k) + ": response[" + std::to_string(k) +
                                  "] is not finite");
  }
}

FrequencyResponseData parse_frf_csv(std::istream& in, double sample_time,
                                    const std::string& source) {
  check_sample_time(sample_time);
  FrequencyResponseData data;
  data.sample_time = sample_time;
  data.source = source;
  std::vector<double> f;
  std::vector<std::complex<double>> h;
  std::string line;
  int line_number = 0;
  bool have_header = false;
  Columns columns = Columns::re_im;
  std::vector<std::string> names;
  const double nyquist = 0.5 / sample_time;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::string where = source + ":" + std::to_string(line_number);
    auto fields = split_fields(text);
    if (!have_header) {
      for (auto& n : fields) n = lower(n);
      if (fields == std::vector<std::string>{"hz", "re", "im"}) {
        columns = Columns::re_im;
      } else if (fields == std::vector<std::string>{"hz", "mag_db", "phase_deg"}) {
        columns = Columns::mag_phase;
      } else {
        throw std::invalid_argument(
            where + ": header must be 'hz,re,im' or 'hz,mag_db,phase_deg', got '" + text + "'");
      }
      names = fields;
      have_header = true;
      continue;
    }
    if (fields.size() != 3)
      throw std::invalid_argument(where + ": expected 3 comma-separated values, got " +
                                  std::to_string(fields.size()));
    const double hz = parse_number(fields[0], names[0], where);
    const double x = parse_number(fields[1], names[1], where);
    const double y = parse_number(fields[2], names[2], where);
    if (hz < 0.0) throw std::invalid_argument(where + ": negative frequency " + fields[0]);
    if (hz > nyquist * (1.0 + 1e-12))
      throw std::invalid_argument(where + ": frequency " + fields[0] +
                                  " Hz is above the Nyquist frequency " + std::to_string(nyquist) +
                                  " Hz");
    if (!f.empty() && !(hz > f.back()))
      throw std::invalid_argument(where + ": frequencies must be strictly increasing (" +
                                  fields[0] + " Hz follows " + std::to_string(f.back()) + " Hz)");
    f.push_back(hz);
    if (columns == Columns::re_im) {
      h.emplace_back(x, y);
    } else {
      h.push_back(std::polar(std::pow(10.0, x / 20.0), y * std::numbers::pi / 180.0));
      if (!std::isfinite(h.back().real()) || !std::isfinite(h.back().imag()))
        throw std::invalid_argument(where + ": magnitude " + fields[1] +
                                    " dB overflows (|H| is not finite)");
    }
    data.source_lines.push_back(line_number);
  }
  if (!have_header) throw std::invalid_argument(source + ": empty file (no header line)");
  if (f.empty())
    throw std::invalid_argument(source + ":" + std::to_string(line_number) +
                                ": no data rows after the header");
  data.frequency_hz =
      Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
  data.response = Eigen::Map<const Eigen::VectorXcd>(h.data(), static_cast<Eigen::Index>(h.size()));
  return data;
}

FrequencyResponseData read_frf_csv(const std::filesystem::path& path, double sample_time) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("frf file: cannot open '" + path.string() + "'");
  return parse_frf_csv(in, sample_time, path.string());
}

FrequencyResponseData sample_response(const TransferFunction& h, const Eigen::VectorXd& f_hz) {
  FrequencyResponseData data;
  data.sample_time = h.sample_time();
  data.frequency_hz = f_hz;
  data.response = frequency_response_hz(h, f_hz);
  data.validate();
  return data;
}

FrequencyResponseData sample_response(const StateSpace& sys, const Eigen::VectorXd& f_hz) {
  FrequencyResponseData data;
  data.sample_time = sys.sample_time();
  data.frequency_hz = f_hz;
  data.response = frequency_response_hz(sys, f_hz);
  data.validate();
  return data;
}

}  // namespace qshape::filters::fit
