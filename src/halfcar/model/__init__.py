"""The car and its road: what the paper's section 2 and Tables 1-2 give, before any controller.

Here belong the data files and their checks (``params``: vehicle, road, bump, weights; ``schemas/``), the
named-state linear algebra (``linear``), the plant models of section 2 (``models``) and their modes
(``modal``), the road inputs and the wheelbase delay (``road``), the readings of the paper's ambiguous
passages (``readings``), the systems table (``systems``, ``systems.yaml``), the criteria and metrics with
their units (``criteria``, ISO 2631-1's Wk in ``iso2631``), the study case and its operating point where it
meets a speed (``case``), and populations of cars (``population``). Nothing here designs a controller or
evaluates a closed loop: this package imports no other of the science.
"""
