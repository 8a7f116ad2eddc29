# Wording rules: how a class of the paper's words becomes a test.
#
# Every claim of data/paper/claims.yaml names one rule; no claim carries a
# tolerance of its own. halfcar.evidence.wording applies them, exactly as
# written here.
#
# When they were written and what was known then (so that "rules before results"
# is not claimed where it does not hold):
# - The rules and their bands were set on 2026-12-14, from the words and the
#   paper's own usage, in one pass before this ledger's code compared anything
#   with them, but by someone who knew the values of the earlier ledger (its
#   per-claim tolerances, rho_R = 1). Against those earlier bands, some rules are
#   looser and some stricter:
#     looser  up_to       "up to 49 %": +-3 points before, now +-9.8 (20 %)
#             limited_to  "up to 17 m/s": +-2 m/s before, now +-3.4 (20 %)
#             negligible  "no effect on handling": 1 % before, now 2 %; "no further
#                         improvement" (Fig 8): 1 point of improvement before, now 2 %
#     stricter about      "about 7 %": +-3 points before, now +-1.4; "about 3.5 %": +-2, now +-1;
#                         "about 11 %": +-3, now +-2.2
#             comparable  "follows", "as effective as": within a factor 2 or 1.5 before, now 20 %
#             negligible  "negligible compromise at the wheel hop": at most twice the passive
#                         spectrum before, now a band RMS at most 2 % higher
#             in_range    "from 7 to 10 m/s": 1 m/s of slack on each side before, none now
#   With the values of 2026-12-14, only two rows passed because a band was
#   loosened, both calibrated (rho_R is fitted to them, so they are not counted):
#   F6-peak-49 (52.1 against 49 +- 3 before) and F6-limit-17 in the pade and exact
#   modes (14.8-14.9 against 17 +- 2). No validated verdict depended on a loosened
#   band: C1-handling-0 (0.7 % at most) and F8-optimum (0.5 % at most) pass the
#   earlier bands too. C2-ride-7@paper (9.2 %) passed the earlier +-3 and is
#   "partly" now.
# - On 2026-12-16 "partly" was made strict, knowing every verdict: until then the
#   code also granted "partly" when at least half of a sentence's cases passed, and
#   it counted a frequency range's coverage and each of its edges as separate cases,
#   although the rule below makes them one test. Both made "partly" easier than this
#   file said. The change only moves rows from "partly" to "not reproduced"; the
#   report gave the counts under both definitions. No band or threshold was
#   changed with it.
# - On 2026-12-23 (revision 3) the plots were read as a reader reads them: the
#   visible relation for frequency ranges, and peaks counted over the whole
#   analysis band. Its reasons and what was known are in the history below; the
#   report gives the counts under revisions 2 and 3 (claims.csv,
#   verdict_previous) and every statement that moved.
#
# One meaning of "partly" for every row: a claim that fails as stated is
# "partly" reproduced when the same test made half as demanding passes in every
# case the sentence covers (tolerances doubled, thresholds halved, ranges twice as
# wide, band fractions halved, edge factors squared); otherwise it is "not
# reproduced". A case is one application of the rule's test: one system, pair of
# systems or criterion the sentence covers.
#
# margin: the signed distance from our value to the nearest boundary of the
# reproduced band, in the claim's own unit: positive inside (reproduced),
# negative outside. A small margin is a fragile verdict.

# The same history, for the report's method section.
history:
  - {date: "2026-12-14", revision: 1, change: "the rules and their bands written, from the words and the paper's own usage", known: "the earlier ledger's values and per-claim tolerances (rho_R = 1); the bands moved against those are listed in this file's header"}
  - {date: "2026-12-16", revision: 2, change: "'partly' made strict: the half-as-demanding test must pass in every case, and a frequency range's coverage and edges are one case", known: "every verdict of the ledger; the change only moves rows from partly to not reproduced, and no band or threshold changed with it"}
  - date: "2026-12-23"
    revision: 3
    change: "the plots read as a reader reads them. frequency_range: 'below' and 'above' hold where the two amplitude spectra differ visibly, by more than the negligible tolerance (2 %), or, where the sentence says 'significant' or 'remarkable', by the significant threshold (5 %); coverage and edges alike use that visible relation, so an edge is where the relation stops holding by more than the threshold. peak_count: peaks and their prominence are taken over the analysis band, the plots' whole frequency axis; a sentence that places its peaks (at the body's natural frequencies) counts only the peaks in that named band (the claim's peaks_in); one that says the spectra are 'dominated' by the peak needs that peak to be the highest point of the spectrum over the analysis band (dominant). The claim's band of a peak_count claim was revision 2's counting window; revision 3 does not read it"
    why: "The paper's PSD figures are drawn on log axes, several decades high, with lines of ordinary width: two curves 0.3 % apart (a ratio of 0.997) or crossing by 1 % are one line to a reader, so an edge taken where a ratio crosses exactly 1 is not the edge a reader sees. The rules already name the resolution they grant the paper's figures: the negligible tolerance, 'below the resolution of the bar charts and curves' (applied to the amplitude, the square root of the PSD, as to an RMS); and a band said to gain 'significantly' ends where the gain stops being significant, the rules' own 5 %. A reader counts the peaks of a whole plot and sees which one dominates it: a window that stops at 7.28 Hz hides a peak at 8.95 Hz."
    known: "every verdict of the ledger under revision 2, and the measurements that prompted the revision (issue 29, measured on 56701d6): F4a-SA-attenuates' lower edge at 0.1 Hz where the ratio is 0.997; F7b-LA-RSD's upper edge at 30 Hz after a 1 % near-crossing at 4 Hz; F7c-LA-HPA's edges without its significance threshold; F4c-one-peak's dominant peak in paper mode at 8.95 Hz, outside its window, while the Padé and exact roads pass on a bump 5 dB below it; F4c-two-peaks' second peak of 0.85 dB. Written down before the revised rules were run; applied to every row, the rows reproduced under revision 2 included, and the report gives the counts under both revisions with every statement that moved."

partly: "fails as stated, but the same test made half as demanding (tolerances doubled, thresholds halved, ranges twice as wide, band fractions halved, edge factors squared) passes in every case the sentence covers"

# Two values closer than this (relative difference of RMS, peaks or settling
# times, %) are a tie: a difference the "negligible" rule calls negligible
# cannot make one system better than another.
tie_pct: 2.0

# Frequency bands named by words, from the paper's Table 4 natural frequencies
# (Hz = rad/s / 2 pi): heave 1.288, pitch 1.671, wheel hop 9.099 and 12.468.
named_bands_hz:
  low_frequencies: [0.1, 0.644]       # below half the body heave frequency: clearly under the body resonances
  body_resonance: [1.031, 2.089]      # heave / 1.25 to pitch x 1.25
  wheel_hop: [7.279, 15.585]          # the lower wheel hop / 1.25 to the upper x 1.25
  below_wheel_hop: [0.1, 7.279]       # where the body's peaks are looked for

rules:
  printed_value:
    words: "a number printed in a table (Tables 4 and 5)"
    test: "|ours / paper - 1| <= tolerance"
    tolerance_rel: 0.02
    reason: "The tables come from the same equations the replication solves; a 2 % band covers the rounding of the printed digits and of the parameters of Table 1 (printed to 4 significant figures), and nothing more."
  about:
    words: "about X; an improvement (a degradation) of X %"
    test: "|ours - X| <= max(tolerance_rel |X|, floor)"
    tolerance_rel: 0.2
    floor: 1.0
    reason: "'About' is an approximate figure read from a plot or rounded; 20 % of the value is the usual reading of 'approximately'. For percentages close to zero a relative band vanishes, so a floor of one unit (one percentage point) applies."
  up_to:
    words: "up to X (over a stated range)"
    test: "the largest value over the range is 'about' X"
    tolerance_rel: 0.2
    floor: 1.0
    reason: "'Up to X' names the best value reached; it is judged as 'about' applied to the maximum."
  in_range:
    words: "is achieved at (happens) from a to b"
    test: "a <= ours <= b"
    reason: "A range of the paper's own; half as demanding is the range widened by half its width on each side."
  more_than:
    words: "more than X; a reduction of more than X %"
    test: "ours > X"
    reason: "The words set a one-sided bound; half as demanding is more than X / 2."
  significant:
    words: "significant(ly); remarkable; substantially; very effectively"
    test: "improvement >= threshold (relative reduction of an RMS, or of a band RMS for a spectrum)"
    threshold_pct: 5.0
    reason: "The paper calls a 7 % ride gain 'significant' (conclusion 2), so its threshold is at most 7 %; 5 % is the smallest change that clearly exceeds the 2 % called negligible below."
  negligible:
    words: "negligible; no effect; no further improvement"
    test: "|change| <= tolerance (relative change of an RMS or band RMS, %)"
    tolerance_pct: 2.0
    reason: "A change a reader of the paper's figures could not see: 2 % is below the resolution of the bar charts and curves of Figs 5-8."
  comparable:
    words: "comparable; follows (a spectrum following another); as effective as"
    test: "|ours / reference - 1| <= tolerance (RMS, band RMS or amplitude spectrum)"
    tolerance_pct: 20.0
    reason: "'Comparable' is 'about the same as': the band of 'about'."
  marginally_greater:
    words: "only marginally greater (performance potential)"
    test: "the better system's advantage, the largest relative RMS difference in its favour, is > tie and <= tolerance"
    tolerance_pct: 20.0
    reason: "'Marginally greater' is greater, but within 'comparable'."
  better_than:
    words: "better than; more improvement than; smaller; better damped; quicker"
    test: "relative difference in the stated direction > tie_pct, for every case the sentence covers"
    reason: "An ordering: a difference the rules call negligible is a tie, not an order."
  better_than_all:
    words: "better than all other systems; the best performance over all other systems"
    test: "'better than' against every other system named, on every criterion named"
    reason: "'All' means all: each other system and each criterion is a case."
  limited_to:
    words: "is limited to (low speeds), up to X"
    test: "the highest speed at which the gain is still 'significant' is 'about' X"
    tolerance_rel: 0.2
    floor: 1.0
    reason: "'Limited to ... up to X' says where the effect stops mattering; 'significant' defines mattering, 'about' the precision of X."
  mainly:
    words: "mainly in (a criterion)"
    test: "the named criterion's gain is the largest of the criteria, ahead of the next by more than tie_pct"
    reason: "'Mainly' singles one criterion out among the five of Table 5."
  frequency_range:
    words: "in the frequency range f1 to f2 Hz; above f Hz; at low frequencies; around body resonance; at the wheel-hop frequency"
    test: "one test per system, coverage and edges together: the relation holds visibly (below or above: the amplitude spectra differ by more than the negligible tolerance, or by the significant threshold where the sentence says significant; comparable: within the comparable tolerance) on at least min_fraction of the band (log-spaced grid), and each stated edge inside the analysis band lies within a factor edge_factor of where the relation stops holding visibly"
    min_fraction: 0.9
    edge_factor: 1.5
    reason: "The paper reads bands off log-frequency plots: 90 % of the band allows a crossing or two of nearly equal curves, and a factor 1.5 (about half an octave) is what an edge read off a small log plot is good to. Edges are tested so that a band much wider or narrower than stated does not pass."
  peak_count:
    words: "two sharp peaks; a wide band peak"
    test: "over the analysis band, the spectrum has exactly the stated number of peaks of at least min_prominence_db over the lowest point between them and any higher peak (or the band's end), counting only the peaks inside the named band where the sentence places them; where it says the spectrum is dominated by its peak, that peak is the spectrum's highest point over the analysis band"
    min_prominence_db: 3.0
    reason: "The half-power (3 dB) convention decides what counts as a peak."
