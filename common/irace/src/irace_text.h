// How irace 3.5 (and R) write and read the words and numbers of a parameter space: shared by
// the expression language, the parameters-file parser and the command lines.
#pragma once

#include <string>
#include <string_view>

namespace shepherd::irace {

// R's as.character for a number: up to 15 significant digits, no exponent for ordinary
// magnitudes. Used when a number meets a string in a comparison, and to print values.
std::string FormatNumberR(double x);
// The same text appended to `out` (ToCommandLine builds a command line without temporaries).
void AppendNumberR(double x, std::string& out);

// Reads a finite decimal number as R would here (no hexadecimal or other strtod extensions);
// false if `text` is not one.
bool ParseNumber(std::string_view text, double* out);

// v rounded to `digits` decimal places, half to even, never "-0" (irace's real values).
double RoundDecimals(double v, int digits);

// s without leading and trailing white space.
std::string_view Trim(std::string_view s);

// Whether c may appear in a parameter name ([._A-Za-z0-9]).
bool IsNameChar(char c);

}  // namespace shepherd::irace
