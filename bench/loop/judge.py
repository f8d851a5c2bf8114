"""Each case of bench/loop/run.sh against issue 16's acceptance, from the loop files (README,
"Loop file (HDF5)"): an effect's data named (effect, or ambiguous with it named; the confusable
pair fluid_drag / rate_friction may come out ambiguous, never as a third effect) with the RMSE
after <= 1.5x the realised noise; a change outside the library unexplained or none; noise-only
draws adding an effect in <= 10% with the Clopper-Pearson 95% upper bound <= 12%, and the one
null draw on packings of its own adding none.
Usage: judge.py CASE:NOISE_RMS:LOOP.h5 ..."""
import sys

import h5py

CONFUSABLE = {"fluid_drag": "rate_friction", "rate_friction": "fluid_drag"}


def text(a):
    return a.decode() if isinstance(a, bytes) else str(a)


def main(entries):
    print("case                        verdict       names                      rmse before -> after  noise   holds")
    for e in entries:
        case, rms, path = e.split(":", 2)
        with h5py.File(path, "r") as f:
            a = f.attrs
            verdict, names = text(a["verdict"]), [n for n in text(a["names"]).split(",") if n]
            before, after = float(a["rmse_log_before"]), float(a["rmse_log_after"])
            if case == "null":
                nd = f["null_draws"].attrs
                draws, added, upper = int(nd["draws"]), int(nd["effect"]), float(nd["effect_upper95"])
                holds = added <= 0.10 * draws and upper <= 0.12 and verdict != "effect"
                names = [f"bootstrap: {added}/{draws} added, CP upper {upper:.3f}"]
            elif case == "outside":
                holds = verdict in ("unexplained", "none")
            else:
                name = case.split("=")[0]
                named = verdict in ("effect", "ambiguous") and name in names
                third = [n for n in names if n not in (name, CONFUSABLE.get(name))]
                holds = named and not third and (verdict != "effect" or after <= 1.5 * float(rms))
        print(f"{case:27s} {verdict:13s} {','.join(names):26s} {before:6.3f} -> {after:6.3f}       {rms:6s}  {'yes' if holds else 'NO'}")


if __name__ == "__main__":
    main(sys.argv[1:])
