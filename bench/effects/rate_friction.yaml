# Rate-dependent friction at the top of its prior (a = 0.02, v_ref = 1 um/s) against the
# baseline, at 0.5, 1 and 2.5 Hz, on the same packings of the quick replica. The baseline's
# replicas are one computation per packing at every frequency (the frequency is not in their
# id: nothing in them reads the physical clock); with the rate law on, each frequency is its
# own replica. d ln N_L / d ln f = (paired change 0.5 -> 2.5 Hz) / ln 5.
name: effect_rate_friction
seed: 12
base: ../../configs/quick_uncalibrated.yaml
packings: 8
set:
  loading.cycles: 30
factors:
  material.contact.tangential: ["{law: coulomb, kappa: 1.0, mu: 0.5}",
                                "{law: rate_friction, kappa: 1.0, mu: 0.5, a: 0.02}"]
  loading.frequency: [0.5, 1.0, 2.5]
