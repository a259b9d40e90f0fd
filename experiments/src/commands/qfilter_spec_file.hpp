#pragma once
// `qshape qfilter --spec FILE.toml`: every field of the command line in a TOML file, under the
// long option's name without dashes ('-' -> '_'), and the bounds as [[bound]] tables:
//
//     fs = 26400.0
//     f0 = 1000.0
//     bw = 400.0          # or alpha
//     m = 2
//     nk = 32
//     [[bound]]
//     hz = 0.0            # a point; on = "q" (default) or "sensitivity"
//     db = -50.0
//     [[bound]]
//     on = "q"
//     band_hz = [11000.0, 13200.0]
//     db = -50.0
//
// Bounds may also be `constraint = ["q:0:-50", ...]`, `band = ["q:11000-13200:-50", ...]` and
// `constraints = "FILE.csv"`, as the options (file names relative to the working directory, as
// on the command line). An option given on the command line wins over its
// key; any bound option given there (--constraint, --band, --constraints) replaces all the file's
// bounds. Errors throw std::invalid_argument as "FILE:LINE: KEY: what", KEY like "bound[2].db"
// (entries counted from 0).
#include <functional>
#include <string>
#include <string_view>

#include "commands/qfilter_arguments.hpp"

namespace qshape::cli {

// Whether an option ("--fs") was given on the command line.
using OptionGiven = std::function<bool(std::string_view option)>;

// Reads TOML text (`source` names it in messages) onto `args`, skipping the keys whose option
// `given` reports, and records in args.origins where each key taken was set.
void apply_qfilter_spec(std::string_view text, const std::string& source, const OptionGiven& given,
                        QFilterArguments& args);
// The same from args.spec_file.
void apply_qfilter_spec_file(const OptionGiven& given, QFilterArguments& args);

}  // namespace qshape::cli
