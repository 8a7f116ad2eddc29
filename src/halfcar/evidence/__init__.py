"""Evidence: the claims ledger and its wording rules, the rho_R calibration, the ambiguity register and
the robustness of the verdicts over populations of cars. Imports the science, never the presentation or the
workflow glue."""
