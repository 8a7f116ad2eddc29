# Frequency weighting Wk of ISO 2631-1:1997 "Mechanical vibration and shock - Evaluation of human
# exposure to whole-body vibration - Part 1: General requirements": the principal weighting for
# vertical (z-axis) acceleration of a seated person, for comfort and health. Annex A (normative)
# defines each weighting as a product of rational factors in p = j 2 pi f (its table of the principal
# weightings gives Wk's parameters):
#
#   band limiting, high pass  Hh(p) = 1 / (1 + sqrt(2) w1 / p + (w1 / p)^2)            (second-order Butterworth)
#   band limiting, low pass   Hl(p) = 1 / (1 + sqrt(2) p / w2 + (p / w2)^2)            (second-order Butterworth)
#   a-v transition            Ht(p) = (1 + p / w3) / (1 + p / (Q4 w4) + (p / w4)^2)
#   upward step               Hs(p) = (1 + p / (Q5 w5) + (p / w5)^2) / (1 + p / (Q6 w6) + (p / w6)^2) (w5 / w6)^2
#
# with w_i = 2 pi f_i, and Wk(p) = Hh Hl Ht Hs (gain 1 in the 5-8 Hz plateau, about 0.5 below 2 Hz).
# halfcar.model.iso2631 realises it from these values; report/tables/iso2631_wk.csv evaluates it at the
# nominal one-third-octave centres below.
source: "ISO 2631-1:1997, Annex A (normative, mathematical definition of the frequency weightings): the transfer functions' parameters for the principal weighting Wk (f1-f6, Q1, Q2, Q4-Q6)"
f1_hz: 0.4       # band-limiting high pass corner (Q1 = 1/sqrt(2))
f2_hz: 100.0     # band-limiting low pass corner (Q2 = 1/sqrt(2))
Q1: 0.7071067811865476
Q2: 0.7071067811865476
f3_hz: 12.5      # acceleration-velocity transition: numerator corner
f4_hz: 12.5      # acceleration-velocity transition: denominator corner
Q4: 0.63
f5_hz: 2.37      # upward step: numerator corner
Q5: 0.91
f6_hz: 3.35      # upward step: denominator corner
Q6: 0.91

# Table 3 of ISO 2631-1:1997 ("Principal frequency weightings in one-third octaves"): the nominal
# one-third-octave centre frequencies (the preferred numbers of IEC 61260 / ISO 266, the table's
# frequency column) and the Wk weighting factor at each, tabulated x 1000. The standard computes the
# factors at these nominal frequencies (they agree with Annex A's formulas there to 0.3 %, and at the
# exact base-10 centres 10^(x/10) only to 1.4 %). The code reads the frequencies (where
# report/tables/iso2631_wk.csv evaluates the filter), never the factors: they are the reference a test
# compares the realised filter with.
table3_source: "ISO 2631-1:1997, Table 3, column Wk (weighting factor x 1000), bands 0.5-80 Hz"
table3:
  frequency_hz: [0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0]
  wk_x1000:     [418, 459, 477, 482, 484, 494, 531, 631, 804, 967, 1039, 1054, 1036, 988, 902, 768, 636, 513, 405, 314, 246, 186, 132]
