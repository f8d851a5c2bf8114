# Converts a liq packing file (box line `xlo xhi ylo yhi zlo zhi`, then `x y z r`, metres)
# into a LAMMPS/LIGGGHTS data file for atom_style sphere/granular: id type diameter density x y z.
# Usage: awk -v density=2640 -f to_data.awk packing.txt > packing.data
{ sub(/#.*/, "") }
NF == 0 { next }
!have_box { xlo=$1; xhi=$2; ylo=$3; yhi=$4; zlo=$5; zhi=$6; have_box=1; next }
{ n++; x[n]=$1; y[n]=$2; z[n]=$3; r[n]=$4 }
END {
  printf "liq packing for peer benchmark\n\n%d atoms\n1 atom types\n\n", n
  printf "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms # sphere\n\n", xlo, xhi, ylo, yhi, zlo, zhi
  for (i = 1; i <= n; i++) printf "%d 1 %.17g %.17g %.17g %.17g %.17g\n", i, 2*r[i], density, x[i], y[i], z[i]
}
