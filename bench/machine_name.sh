# Sourced by bench/run.sh, fuzz.sh and mpi_ppo.sh: sets machine to this machine's results
# directory name under bench/results/, "<cores>core-<CPU model name>". A model name without a
# model number (a VM's "AMD EPYC") names several processors: the CPU family and model are added
# then ("2core-AMD-EPYC-f26m2"), so different machines do not share a directory.
cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //; s/(R)//g; s/(TM)//g; s/ CPU//; s/@.*//; s/ *$//' | tr ' ' '-' | tr -s '-')
if [[ -n $cpu && ! $cpu =~ [0-9] ]]; then
  cpu="$cpu-f$(grep -m1 '^cpu family' /proc/cpuinfo | sed 's/.*: //')m$(grep -m1 '^model[[:space:]]' /proc/cpuinfo | sed 's/.*: //')"
fi
machine="$(nproc)core-${cpu:-unknown}"
