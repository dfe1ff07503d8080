#pragma once
namespace vecsym {
/// "vecsym 0.1.0": what `vecsym --version` prints and the report's "generator".
const char* version_string();
}  // namespace vecsym
