#pragma once
// Which solver a case runs (simulation.solver). The behaviour behind each kind, what it accepts and
// what it costs, is its entry in solvers/solver_registry; the case layer only knows the names.
#include <array>
#include <string_view>

namespace lcmsph {

enum class SolverKind { wcsph, darcy, darcy_cv };

struct SolverName {
  SolverKind kind;
  std::string_view name;  // as written in the case file
};

// In the order `lcmsph check` and the error messages list them.
inline constexpr std::array<SolverName, 3> kSolverNames{
    {{SolverKind::wcsph, "wcsph"}, {SolverKind::darcy, "darcy"}, {SolverKind::darcy_cv, "darcy_cv"}}};

constexpr std::string_view solver_name(SolverKind kind) {
  for (const SolverName& s : kSolverNames)
    if (s.kind == kind) return s.name;
  return "?";
}

}  // namespace lcmsph
