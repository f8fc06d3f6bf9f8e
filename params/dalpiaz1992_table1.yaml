# Table 1 of Dalpiaz & Maggiore 1992 -- the paper's own (unreduced) values, as printed.
#
# Symbol convention (docs/params-format.md): a prime becomes "p" (m1' -> m1p, k2'' -> k2pp,
# k2''' -> k2ppp, g1' -> g1p_*, eta' -> eta_p, b' -> b_p, d' -> d_p); mu = friction
# coefficient; i = R2/R1; T = dy2/dx2; fn1..fn3 = natural frequencies. A quantity the table
# prints as a range "a ÷ b†" (depending on the mechanism position) is a [low, high] range.
#
# The OCR of the table (file 000_1662ddc7e52fbece.txt) lost the symbols' primes and the whole
# unit column except "(mm) (mm)" for b', d'. The values below are in the units the paper
# evidently used (kg, N/um = MN/m, s, mm, mPa*s, um, N, Hz); the loader converts to SI.
# Why each garbled entry is read the way it is: docs/reconstruction-dalpiaz1992.md.
# Model-side re-readings and adjustments (none here!) live in
# params/dalpiaz1992_model_adjustments.yaml.
table: dalpiaz1992_table1
paper: dalpiaz1992
title: "Table 1 - Values of the model parameters and natural frequencies"
citation: "G. Dalpiaz, A. Maggiore, Monitoring automatic machines, Mechanical Systems and Signal Processing 6(6), 1992, 517-534"
notes: >-
  Unreduced values (lower-lever quantities on the arc of radius R1, primed). The reduction
  to the upper lever extremity is Eq. (2), machdyn.models.reduction. Footnotes of the table:
  '*' neglecting the Hertzian stiffness (variable); '†' depending on the mechanism position.
values:
  m1p:
    value: 0.501
    unit: kg
    symbol: "m1'"
    description: "mass of the lower part of the lever and the rollers, on the arc of radius R1 (unreduced)"
    source: >-
      Table 1 (garbled OCR: symbol printed as '4', value '0.501' legible); read as the
      unreduced m1' (not the reduced m1) because fn3 = 1693-1700 Hz is the m1 mode on k1 + k2
      and needs a reduced mass of 0.64-0.72 kg: m1'/i^2 = 0.693 kg gives fn3 = 1628 Hz, while
      0.501 kg taken as already reduced gives 1912 Hz
  m2:
    value: 0.215
    unit: kg
    description: "mass of the upper part of the lever and a portion of the connecting rod (on the arc of radius R2)"
    source: "Table 1, Dalpiaz & Maggiore 1992"
  m3:
    value: 2.165
    unit: kg
    description: "mass of the translating components including the other portion of the connecting rod"
    source: >-
      Table 1, Dalpiaz & Maggiore 1992 (legible). 0.2165 kg was considered and rejected:
      it puts fn1 at 280-380 Hz, far from the 135-145 Hz the same table prints
  k1p:
    value: 50.0
    unit: MN/m
    symbol: "k1'"
    description: "stiffness of the cam rib (Hertzian contact NOT included), on the arc of radius R1"
    source: >-
      Table 1 (OCR '50*'); the asterisk is the table footnote 'neglecting the Hertzian
      stiffness (variable)'. Unit column lost; read as N/um = MN/m, the only unit that makes
      fn3 = sqrt((k1'/i^2 + k2)/(m1'/i^2))/(2 pi) ~ 1.6-1.7 kHz as the table prints
  k2p:
    value: 37.8
    unit: MN/m
    symbol: "k2'"
    description: "stiffness of the lower part of the lever and the roller pins, on the arc of radius R1"
    source: "Table 1, Dalpiaz & Maggiore 1992 (unit column lost; MN/m as k1')"
  k2pp:
    value: 110.0
    unit: MN/m
    symbol: "k2''"
    description: "bending stiffness of the lever pin (pivot)"
    source: "Table 1, Dalpiaz & Maggiore 1992 (unit column lost; MN/m as k1')"
  k2ppp:
    value: 3.2
    unit: MN/m
    symbol: "k2'''"
    description: "stiffness of the upper part of the lever and the lever-rod pin, on the arc of radius R2"
    source: >-
      Table 1, Dalpiaz & Maggiore 1992 ('3.2' legible). Low next to k2', k2'' but right:
      it makes the reduced k2 = 2.76 MN/m, which puts fn1 at 141-151 Hz at T = 1 (Table:
      135-145 Hz); the alternative reading 32 gives k2 = 12.3 MN/m and fn1 = 215-247 Hz
      at T = 1 over the k3 range (still 191 Hz with k3 lowered 30 % to 4.55 MN/m)
  k3:
    value: [6.5, 11.1]
    unit: MN/m
    description: "stiffness of the rod-translating member pin plus bending of the translating member (varies with position)"
    source: "Table 1 (OCR '6.5+ ll.lt' = '6.5 ÷ 11.1†', † depending on the mechanism position); unit MN/m as k1'"
  q:
    value: 5.8e-5
    unit: s
    description: "proportionality constant between damper coefficients and stiffnesses, c_j = q k_j"
    source: >-
      reconstructed - the exponent is lost: Table 1 (garbled OCR: '5.8 - lo-''); read as 5.8e-5 s because the exponent digit is
      lost and 10^-5 is the only decade giving plausible damping: modal damping ratio
      zeta ~ q omega / 2 = 2.6 % at fn1 = 140 Hz and 31 % at fn3 = 1700 Hz; 10^-4 makes
      the 1.7 kHz mode overdamped (zeta 3.1) and 10^-6 leaves 0.26 % at 140 Hz
  b_p:
    value: 13.2
    unit: mm
    symbol: "b'"
    description: "roller length (squeeze-film width in Eq. (1))"
    source: "Table 1, Dalpiaz & Maggiore 1992 (unit '(mm)' legible)"
  d_p:
    value: 32.0
    unit: mm
    symbol: "d'"
    description: "roller diameter (Eq. (1))"
    source: "Table 1, Dalpiaz & Maggiore 1992 (unit '(mm)' legible)"
  eta_p:
    value: 30.0
    unit: mPa*s
    symbol: "eta'"
    description: "lubricant dynamic viscosity (Eq. (1), squeeze damping in the cam-roller backlash)"
    source: >-
      Table 1 (garbled OCR: symbol '1)'', value '30', unit lost); read as 30 mPa*s
      (= 0.030 Pa*s) because that is a light machine oil at running temperature
      (ISO VG 32 at 40 C is ~28 mPa*s); 30 Pa*s would be a bitumen-like grease and
      30 uPa*s a gas
  g1p_normal:
    value: 30.0
    unit: um
    symbol: "g1' (normal)"
    description: "cam rib - roller backlash, sound condition, on the arc of radius R1"
    source: "Table 1, Dalpiaz & Maggiore 1992 (unit lost; um from the text: 'from 30 to 125 um', Section 3.2)"
  g1p_increased:
    value: 125.0
    unit: um
    symbol: "g1' (increased)"
    description: "cam rib - roller backlash, artificially increased (about four times the sound one, Section 2.1)"
    source: "Table 1, Dalpiaz & Maggiore 1992 (unit lost; um from the text, Section 3.2)"
  g2:
    value: 60.0
    unit: um
    description: "total backlash of the two connecting-rod bearings"
    source: "Table 1, Dalpiaz & Maggiore 1992 (unit lost; um as g1')"
  Fls:
    value: 10.0
    unit: N
    symbol: "F_ls"
    description: "lip-seal friction force on the translating member"
    source: "Table 1, Dalpiaz & Maggiore 1992 (OCR 'IS' = F_ls, value 10; unit N)"
  mu:
    value: 0.2
    unit: "1"
    symbol: "µ"
    description: "coefficient of friction in the prismatic pair"
    source: "Table 1, Dalpiaz & Maggiore 1992 (OCR 'CL' = mu)"
  i:
    value: 0.85
    unit: "1"
    symbol: "i = R2/R1"
    description: "lever ratio, upper arm radius R2 over lower arm radius R1"
    source: "Table 1, Dalpiaz & Maggiore 1992"
  T:
    value: [1.00, 1.616]
    unit: "1"
    symbol: "T = dy2/dx2"
    description: "position-dependent coupling ratio between y2 (translating member axis) and x2 (lever upper extremity)"
    source: >-
      Table 1 (garbled OCR: '1-616 1*00t', i.e. '1.616 [÷] 1.00†' with the separator
      lost); read literally as 1.00 ÷ 1.616. This literal reading is incompatible with the
      fn1 range of the same table (fn1 <= 117 Hz at T = 1.616 for any stiffness within
      +-30 %); the model uses the re-reading 1.00 ÷ 1.016 of
      params/dalpiaz1992_model_adjustments.yaml, see docs/reconstruction-dalpiaz1992.md
  fn1:
    value: [135.0, 145.0]
    unit: Hz
    symbol: "f_n1"
    description: "first natural frequency of the linearised model over the stroke"
    source: "Table 1, Dalpiaz & Maggiore 1992 (OCR '135+' ... '145t' = '135 ÷ 145†')"
  fn2:
    value: [921.0, 1271.0]
    unit: Hz
    symbol: "f_n2"
    description: "second natural frequency of the linearised model over the stroke"
    source: "Table 1, Dalpiaz & Maggiore 1992 (OCR '921+' ... '1271t')"
  fn3:
    value: [1693.0, 1700.0]
    unit: Hz
    symbol: "f_n3"
    description: "third natural frequency of the linearised model over the stroke"
    source: "Table 1, Dalpiaz & Maggiore 1992 (OCR '1693+' ... '1700t')"
