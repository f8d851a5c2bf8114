# The seed paper's numbers, exactly as published: Tables 1-5, the counts of section 4.1 and the
# claims the text makes about them (../shared/seed/000_2c40f7b39448fe6a.txt; schema: README.md,
# "Measured data sets"). Where the paper contradicts itself, both versions are here; no number is
# corrected. Where an entry needs a reading of the text (whose count a number is, which plan row
# it belongs to, a condition taken from another section), its note says so, and the checks name
# such conditions as this set's reading. `liq data check configs/measured/seed_paper.yaml` lists
# what disagrees.
# Every number: {value (or min and max), unit, provenance, source: lab | model}; a number
# without provenance or source takes its entry's.
name: seed_paper
reference: >-
  Zhang J., Yang J., Xu C., Li X., Liu C., Abbas M.S.: liquefaction of saturated silty sand under
  subway-train vibration, GDS dynamic triaxial tests and a PFC3D 5.0 model (the project's seed paper)

defaults:
  sigma_lnN: {value: 0.3, unit: "-", source: lab,
              provenance: "not published (no replicate tests): liq's default lab scatter, DESIGN.md section 6"}

material:  # the sand, Table 1
  provenance: "Table 1"
  source: lab
  Gs: {value: 2.64, unit: "-"}
  e_min: {value: 0.48, unit: "-"}
  e_max: {value: 1.01, unit: "-"}
  Cu: {value: 2.25, unit: "-"}
  Cc: {value: 0.8, unit: "-"}

assumptions:  # not the paper's: bounds a check needs, stated so that anyone can change them
  phi_cs_max: {value: 40, unit: deg,
               provenance: "liq: a generous upper bound of a silty sand's critical-state friction angle"}

plan:  # Table 2, the dynamic triaxial test plan ("Axial Load 100 + 30": sigma3c 100 kPa, q_s 30 kPa)
  - number: 1
    provenance: "Table 2, row 1"
    source: lab
    conditions:
      sigma3c: {value: 100, unit: kPa}
      q_s: {value: 30, unit: kPa}
      f: {value: 1, unit: Hz}
      sigma_d: {value: 10, unit: kPa}
      waveform: biased_sine  # section 2.2.4
  - number: 2
    provenance: "Table 2, row 2"
    source: lab
    conditions:
      sigma3c: {value: 100, unit: kPa}
      q_s: {value: 30, unit: kPa}
      f: {value: 1, unit: Hz}
      sigma_d: {value: 15, unit: kPa}
      waveform: biased_sine
  - number: 3
    provenance: "Table 2, row 3"
    source: lab
    conditions:
      sigma3c: {value: 100, unit: kPa}
      q_s: {value: 30, unit: kPa}
      f: {value: 1, unit: Hz}
      sigma_d: {value: 20, unit: kPa}
      waveform: biased_sine
  - number: 4
    provenance: "Table 2, row 4"
    source: lab
    conditions:
      sigma3c: {value: 100, unit: kPa}
      q_s: {value: 30, unit: kPa}
      f: {value: 0.5, unit: Hz}
      sigma_d: {value: 15, unit: kPa}
      waveform: biased_sine
  - number: 5
    provenance: "Table 2, row 5"
    source: lab
    conditions:
      sigma3c: {value: 100, unit: kPa}
      q_s: {value: 30, unit: kPa}
      f: {value: 2.5, unit: Hz}
      sigma_d: {value: 15, unit: kPa}
      waveform: biased_sine
  - number: 6
    label: "6 (Equivalent seismic load)"
    provenance: "Table 2, row 6"
    source: lab
    conditions:
      sigma3c: {value: 100, unit: kPa}
      q_s: {value: 0, unit: kPa}  # "Axial Load 100": no static deviator
      f: {value: 1, unit: Hz}
      sigma_d: {value: 60, unit: kPa}
      waveform: two_way_sine  # section 3.4 (a simulation section): "60 kPa bidirectional waves"

tests:
  # Monotonic CU tests: Table 3 (lab column and simulated column), section 3.5.
  - id: cu_lab
    test: monotonic_cu
    source: lab
    provenance: "Table 3, Test Value"
    conditions:
      sigma3c: {value: 100, unit: kPa,
                provenance: "section 2.2.1 (the study's confining pressure; Table 3 does not state its test's)"}
      Dr: {value: 30, unit: "%", provenance: "section 2.3",
           note: "section 2.3 describes the specimens of the cyclic tests; the CU test's density is not stated"}
      drainage: undrained  # section 3.5: consolidated undrained (CU) triaxial compression
      specimen: cylinder
      diameter: {value: 70, unit: mm, provenance: "section 2.3"}
      height: {value: 140, unit: mm, provenance: "section 2.3"}
    outcomes:
      peak_q: {value: 285, unit: kPa, provenance: "Table 3, Peak strength, Test Value"}
      initial_modulus: {value: 98, unit: MPa, provenance: "Table 3, Initial modulus, Test Value"}
      critical_strain: {value: 2.1, unit: "%", provenance: "Table 3, Critical liquefaction strain, Test Value",
                        note: "which test it belongs to is not stated"}
  - id: cu_model
    test: monotonic_cu
    source: model
    provenance: "Table 3, Simulated Value"
    conditions:
      sigma3c: {value: 100, unit: kPa, provenance: "section 3.4 (target confining pressure 100-200 kPa)",
                note: "the low end of section 3.4's range, the study's confining pressure"}
      drainage: undrained  # section 3.2, constant volume
      volume: constant
      specimen: cylinder
      diameter: {value: 70, unit: mm, provenance: "section 3.4"}
      height: {value: 140, unit: mm, provenance: "section 3.4"}
      strain_rate: {value: 0.5, unit: "%/min", provenance: "section 3.5, step (4)"}
    outcomes:
      peak_q: {value: 272, unit: kPa, provenance: "Table 3, Peak strength, Simulated Value"}
      initial_modulus: {value: 92, unit: MPa, provenance: "Table 3, Initial modulus, Simulated Value"}
      critical_strain: {value: 2.3, unit: "%", provenance: "Table 3, Critical liquefaction strain, Simulated Value"}
      rmse_q: {value: 12.7, unit: kPa, provenance: "section 3.5 (against the lab curve, axial strain 2-5%)"}
    # Figure 7 shows both q-eps_a curves; the paper publishes no points, so there is no q_eps_curve.

  # Table 5: liquefaction cycles and peak pore pressure ratio, lab and simulated, under its own
  # row labels. Table 5 gives sigma_d and f only; q_s, sigma3c and the waveform of a train row are
  # sections 2.2's.
  - id: t5_lab_1
    label: "σd = 10 kPa, f = 0.5 Hz"
    test: cyclic
    source: lab
    provenance: "Table 5, row 1, Experimental"
    conditions:
      sigma_d: {value: 10, unit: kPa, provenance: "Table 5, row 1 label"}
      f: {value: 0.5, unit: Hz, provenance: "Table 5, row 1 label"}
      q_s: {value: 30, unit: kPa, provenance: "sections 2.2.3 and 2.3 (Table 5 gives none)"}
      sigma3c: {value: 100, unit: kPa, provenance: "section 2.2.1"}
      waveform: biased_sine
    outcomes:
      N_L: {value: 59, unit: cycles}
      ru_peak: {value: 0.99, unit: "-"}
  - id: t5_model_1
    label: "σd = 10 kPa, f = 0.5 Hz"
    test: cyclic
    source: model
    provenance: "Table 5, row 1, Simulated"
    conditions:
      sigma_d: {value: 10, unit: kPa, provenance: "Table 5, row 1 label"}
      f: {value: 0.5, unit: Hz, provenance: "Table 5, row 1 label"}
      q_s: {value: 30, unit: kPa, provenance: "sections 2.2.3 and 2.3 (Table 5 gives none)"}
      sigma3c: {value: 100, unit: kPa, provenance: "section 2.2.1"}
      waveform: biased_sine
      volume: constant  # section 3.2: the constant-volume method
    outcomes:
      N_L: {value: 65, unit: cycles}
      ru_peak: {value: 0.95, unit: "-"}
  - id: t5_lab_2
    label: "σd = 20 kPa, f = 0.5 Hz"
    test: cyclic
    source: lab
    provenance: "Table 5, row 2, Experimental"
    conditions:
      sigma_d: {value: 20, unit: kPa, provenance: "Table 5, row 2 label"}
      f: {value: 0.5, unit: Hz, provenance: "Table 5, row 2 label"}
      q_s: {value: 30, unit: kPa, provenance: "sections 2.2.3 and 2.3 (Table 5 gives none)"}
      sigma3c: {value: 100, unit: kPa, provenance: "section 2.2.1"}
      waveform: biased_sine
    outcomes:
      N_L: {value: 103, unit: cycles}
      ru_peak: {value: 1.01, unit: "-"}
  - id: t5_model_2
    label: "σd = 20 kPa, f = 0.5 Hz"
    test: cyclic
    source: model
    provenance: "Table 5, row 2, Simulated"
    conditions:
      sigma_d: {value: 20, unit: kPa, provenance: "Table 5, row 2 label"}
      f: {value: 0.5, unit: Hz, provenance: "Table 5, row 2 label"}
      q_s: {value: 30, unit: kPa, provenance: "sections 2.2.3 and 2.3 (Table 5 gives none)"}
      sigma3c: {value: 100, unit: kPa, provenance: "section 2.2.1"}
      waveform: biased_sine
      volume: constant  # section 3.2: the constant-volume method
    outcomes:
      N_L: {value: 92, unit: cycles}
      ru_peak: {value: 0.97, unit: "-"}
  - id: t5_lab_3
    label: "σd = 20 kPa, f = 0.5 Hz"
    test: cyclic
    source: lab
    provenance: "Table 5, row 3, Experimental"
    conditions:
      sigma_d: {value: 20, unit: kPa, provenance: "Table 5, row 3 label"}
      f: {value: 0.5, unit: Hz, provenance: "Table 5, row 3 label"}
      q_s: {value: 30, unit: kPa, provenance: "sections 2.2.3 and 2.3 (Table 5 gives none)"}
      sigma3c: {value: 100, unit: kPa, provenance: "section 2.2.1"}
      waveform: biased_sine
    outcomes:
      N_L: {value: 170, unit: cycles}
      ru_peak: {value: 0.98, unit: "-"}
  - id: t5_model_3
    label: "σd = 20 kPa, f = 0.5 Hz"
    test: cyclic
    source: model
    provenance: "Table 5, row 3, Simulated"
    conditions:
      sigma_d: {value: 20, unit: kPa, provenance: "Table 5, row 3 label"}
      f: {value: 0.5, unit: Hz, provenance: "Table 5, row 3 label"}
      q_s: {value: 30, unit: kPa, provenance: "sections 2.2.3 and 2.3 (Table 5 gives none)"}
      sigma3c: {value: 100, unit: kPa, provenance: "section 2.2.1"}
      waveform: biased_sine
      volume: constant  # section 3.2: the constant-volume method
    outcomes:
      N_L: {value: 185, unit: cycles}
      ru_peak: {value: 0.94, unit: "-"}
  - id: t5_lab_4
    label: "Seismic load (σd = 60 kPa)"
    test: cyclic
    source: lab
    provenance: "Table 5, row 4, Experimental"
    plan_row: 6  # the plan's only seismic row; Table 5 gives no frequency
    conditions:
      sigma_d: {value: 60, unit: kPa, provenance: "Table 5, row 4 label"}
    outcomes:
      N_L: {value: 13, unit: cycles, note: "plan row 6 (1 Hz, two-way) is this set's reading of 'Seismic load'"}
      ru_peak: {value: 1.02, unit: "-"}
  - id: t5_model_4
    label: "Seismic load (σd = 60 kPa)"
    test: cyclic
    source: model
    provenance: "Table 5, row 4, Simulated"
    plan_row: 6
    conditions:
      sigma_d: {value: 60, unit: kPa, provenance: "Table 5, row 4 label"}
      volume: constant
    outcomes:
      N_L: {value: 11, unit: cycles}
      ru_peak: {value: 0.99, unit: "-"}

  # Section 4.1's counts: "When the amplitude of dynamic stress is 10 kPa, 15 kPa, 20 kPa, and
  # 60 kPa, the sample needs to be vibrated 65, 170, 103, and 13 times"; "When the loading
  # frequency is 0.5 Hz, 1.0 Hz, and 2.5 Hz, the sample reaches liquefaction failure after 59, 170,
  # and 425 vibrations". Two readings here, each in the entries' notes: (1) they are the model's
  # (the paragraph speaks of "the numerical samples"; 59, 103, 170 and 13 are Table 5's lab
  # counts); (2) the text names one condition each; the others are the plan row of Table 2's
  # amplitude series (rows 1-3, 1 Hz), its seismic row 6, and its frequency series (rows 4, 2, 5
  # at sigma_d 15 kPa).
  - id: s41_sd10
    label: "sigma_d 10 kPa (section 4.1)"
    test: cyclic
    source: model
    provenance: "section 4.1, amplitude series"
    plan_row: 1
    outcomes:
      N_L: {value: 65, unit: cycles,
            note: "source model and plan row 1 (1 Hz) are this set's reading: the text gives sigma_d 10 kPa only"}
      du_instant: {value: 9.25, unit: kPa,
                   note: "'instantaneous pore pressures of 9.25 kPa, 9.27 kPa, and 9.30 kPa, respectively' from q_s; the text does not say of which three specimens: taken as the amplitude series"}
  - id: s41_sd15
    label: "sigma_d 15 kPa (section 4.1)"
    test: cyclic
    source: model
    provenance: "section 4.1, amplitude series"
    plan_row: 2
    outcomes:
      N_L: {value: 170, unit: cycles, note: "source and plan row are this set's reading (see s41_sd10)"}
      du_instant: {value: 9.27, unit: kPa, note: "taken as the amplitude series (see s41_sd10)"}
  - id: s41_sd20
    label: "sigma_d 20 kPa (section 4.1)"
    test: cyclic
    source: model
    provenance: "section 4.1, amplitude series"
    plan_row: 3
    outcomes:
      N_L: {value: 103, unit: cycles, note: "source and plan row are this set's reading (see s41_sd10)"}
      du_instant: {value: 9.30, unit: kPa, note: "taken as the amplitude series (see s41_sd10)"}
  - id: s41_sd60
    label: "sigma_d 60 kPa (section 4.1)"
    test: cyclic
    source: model
    provenance: "section 4.1, amplitude series"
    plan_row: 6
    outcomes:
      N_L: {value: 13, unit: cycles, note: "source and plan row are this set's reading (see s41_sd10)"}
  - id: s41_f05
    label: "f 0.5 Hz (section 4.1)"
    test: cyclic
    source: model
    provenance: "section 4.1, frequency series"
    plan_row: 4
    outcomes:
      N_L: {value: 59, unit: cycles,
            note: "source model and plan row 4 (sigma_d 15 kPa) are this set's reading: the text gives f only"}
  - id: s41_f1
    label: "f 1.0 Hz (section 4.1)"
    test: cyclic
    source: model
    provenance: "section 4.1, frequency series"
    plan_row: 2
    outcomes:
      N_L: {value: 170, unit: cycles,
            note: "source model and plan row 2 (sigma_d 15 kPa) are this set's reading: the text gives f only"}
  - id: s41_f25
    label: "f 2.5 Hz (section 4.1)"
    test: cyclic
    source: model
    provenance: "section 4.1, frequency series"
    plan_row: 5
    outcomes:
      N_L: {value: 425, unit: cycles,
            note: "source model and plan row 5 (sigma_d 15 kPa) are this set's reading: the text gives f only"}

  # The conclusions' summary of the model's fabric over its cyclic runs.
  - id: model_fabric
    test: cyclic
    source: model
    provenance: "Conclusions, first paragraph"
    outcomes:
      Z: {value: 4.2, sd: 0.3, unit: "-", note: "'4.2 ± 0.3': whether ± is an sd or a range is not said"}
      Zm: {value: 3.8, sd: 0.2, unit: "-", note: "'3.8 ± 0.2'"}
      porosity: {min: 0.38, max: 0.42, unit: "-"}
      anisotropy: {min: 0.15, max: 0.32, unit: "-"}
      energy_per_cycle: {min: 0.8, max: 1.6, unit: J/m3/cycle}

parameters:  # the paper's PFC model: Table 4 and the text
  - {name: density, value: 2640, unit: kg/m3, provenance: "Table 4"}
  - {name: kn, value: 3e8, unit: N/m, provenance: "Table 4, Normal Contact Stiffness"}
  - {name: ks, value: 3e8, unit: N/m, provenance: "Table 4, Tangential Contact Stiffness"}
  - {name: friction, value: 0.5, unit: "-", provenance: "Table 4, Frictional Coefficient"}
  - {name: local_damping, value: 0.7, unit: "-", provenance: "Table 4, Local Damping"}
  - {name: density, value: 2640, unit: kg/m3, provenance: "section 3.4"}
  - {name: kn, value: 3e8, unit: N/m, provenance: "section 3.4 ('a contact stiffness of 3 × 10^8 N/m')"}
  - {name: friction, value: 1.7, unit: "-", provenance: "section 3.4 ('the friction coefficient (1.7)')"}
  - {name: local_damping, value: 0.7, unit: "-", provenance: "section 3.4 ('damping coefficient (0.7)')"}

claims:  # what the text says about its own numbers
  - claim: relative_difference
    text: "Relative Error (%) 4.6"
    provenance: "Table 3, Peak strength"
    quantity: peak_q
    of: cu_model
    against: cu_lab
    absolute: true
    value: {value: 4.6, unit: "%"}
  - claim: relative_difference
    text: "Relative Error (%) 6.1"
    provenance: "Table 3, Initial modulus"
    quantity: initial_modulus
    of: cu_model
    against: cu_lab
    absolute: true
    value: {value: 6.1, unit: "%"}
  - claim: relative_difference
    text: "Relative Error (%) 9.5"
    provenance: "Table 3, Critical liquefaction strain"
    quantity: critical_strain
    of: cu_model
    against: cu_lab
    absolute: true
    value: {value: 9.5, unit: "%"}
  - claim: max
    text: "Pore pressure, Simulated Value 1.0"
    provenance: "Table 3, Pore pressure"
    note: "Table 3's pore pressure row taken as the peak ru of the cyclic tests, the only pore pressure ratios the paper gives"
    source: model
    quantity: ru_peak
    tests: [t5_model_1, t5_model_2, t5_model_3, t5_model_4]
    value: {value: 1.0, unit: "-"}
  - claim: mean_relative_difference
    text: "Pore pressure, Relative Error (%) 0"
    provenance: "Table 3, Pore pressure"
    note: "taken as the model's peak ru against the lab's over Table 5's rows (Table 3's own 1.0 and 1.0 give 0 % trivially)"
    quantity: ru_peak
    pairs: [[t5_model_1, t5_lab_1], [t5_model_2, t5_lab_2], [t5_model_3, t5_lab_3], [t5_model_4, t5_lab_4]]
    value: {value: 0, unit: "%"}
  - claim: relative_difference
    text: "the experimental liquefaction cycles are 59, while the simulation result is 65, with a relative error of +10.2%"
    provenance: "section 4.1"
    quantity: N_L
    of: t5_model_1
    against: t5_lab_1
    value: {value: 10.2, unit: "%"}
  - claim: relative_difference
    text: "the error between the experimental value (103 cycles) and the simulated value (92 cycles) expands to −10.7%"
    provenance: "section 4.1"
    quantity: N_L
    of: t5_model_2
    against: t5_lab_2
    value: {value: -10.7, unit: "%"}
  - claim: range
    text: "experimental values stabilize in the range of 0.99–1.02"
    provenance: "section 4.1"
    source: lab
    quantity: ru_peak
    tests: [t5_lab_1, t5_lab_2, t5_lab_3, t5_lab_4]
    min: {value: 0.99, unit: "-"}
    max: {value: 1.02, unit: "-"}
  - claim: range
    text: "simulated values only reach 0.94–0.97"
    provenance: "section 4.1"
    quantity: ru_peak
    tests: [t5_model_1, t5_model_2, t5_model_3, t5_model_4]
    min: {value: 0.94, unit: "-"}
    max: {value: 0.97, unit: "-"}
  - claim: mean_relative_difference
    text: "with an average underestimation of 3.5%"
    provenance: "section 4.1"
    quantity: ru_peak
    pairs: [[t5_model_1, t5_lab_1], [t5_model_2, t5_lab_2], [t5_model_3, t5_lab_3], [t5_model_4, t5_lab_4]]
    value: {value: -3.5, unit: "%"}
  - claim: trend
    text: "greater dynamic stress and lower frequency amplitudes will accelerate the occurrence of liquefaction"
    provenance: "section 4.1"
    quantity: N_L
    with: sigma_d
    direction: decreasing
    tests: [s41_sd10, s41_sd15, s41_sd20]
  - claim: trend
    text: "greater dynamic stress and lower frequency amplitudes will accelerate the occurrence of liquefaction"
    provenance: "section 4.1"
    quantity: N_L
    with: f
    direction: increasing
    tests: [s41_f05, s41_f1, s41_f25]
  - claim: trend
    text: "The simulation results are consistent with the laws obtained from indoor experiments"
    provenance: "section 4.1"
    note: "the laws taken as those of the text before it (N_L falls as sigma_d rises), on Table 5's lab rows"
    source: lab
    quantity: N_L
    with: sigma_d
    direction: decreasing
    tests: [t5_lab_1, t5_lab_2, t5_lab_3]
  - claim: relative_difference
    text: "the error is most significant (−15.4%) under seismic loading"
    provenance: "section 5"
    quantity: N_L
    of: t5_model_4
    against: t5_lab_4
    value: {value: -15.4, unit: "%"}
  - claim: relative_difference
    text: "increasing loading frequency (0.5 Hz→2.5 Hz) increases liquefaction cycles by 620%"
    provenance: "section 5"
    quantity: N_L
    of: s41_f25
    against: s41_f05
    value: {value: 620, unit: "%"}
  - claim: order
    text: "the mechanical coordination number is always higher than the coordination number"
    provenance: "section 4.2"
    greater: Zm
    lesser: Z
  - claim: order
    text: "the coordination number curve is always higher than the mechanical coordination number curve"
    provenance: "Conclusions (2)"
    greater: Z
    lesser: Zm
  - claim: studied_range
    text: "frequencies (5–40 Hz)"
    provenance: "Conclusions, first paragraph"
    condition: f
    min: {value: 5, unit: Hz}
    max: {value: 40, unit: Hz}
  - claim: studied_range
    text: "varying dynamic stresses (10–200 kPa)"
    provenance: "Conclusions, first paragraph"
    condition: sigma_d
    min: {value: 10, unit: kPa}
    max: {value: 200, unit: kPa}
  - claim: trend
    text: "the higher the amplitude or frequency of dynamic stress, the faster the accumulation rate of overpressure"
    provenance: "section 4.1"
    note: "a faster accumulation taken as fewer cycles to liquefaction"
    quantity: N_L
    with: f
    direction: decreasing
    tests: [s41_f05, s41_f1, s41_f25]
  - claim: relative_difference
    text: "The linear contact model neglects moment transfer, leading to an 18% reduction in skeleton stiffness"
    provenance: "section 5"
    note: "the skeleton stiffness taken as Table 3's initial modulus, the only stiffness the paper reports"
    quantity: initial_modulus
    of: cu_model
    against: cu_lab
    value: {value: -18, unit: "%"}
  - claim: porosity_trend
    text: "the porosity inside the sample gradually decreases, indicating that the sample becomes denser under cyclic loading"
    provenance: "section 4.3 (and section 5, Conclusions (1) and (3))"
    direction: decreasing
    tests: [t5_model_1, t5_model_2, t5_model_3]
