#!/usr/bin/env python3
"""The arithmetic of one TD3 update (agents/td3.cpp) against the time rl.csv measured for it.

  /usr/bin/python3 bench/td3_flops.py bench/results/MACHINE/rl.csv --ghz 2.45 --flops-per-cycle 32

Counts the matrix products only (2 * in * out * batch FLOP per layer and pass; biases,
activations, the loss and the optimisers' elementwise work are listed apart and are small):
  TD target:      target actor forward, both target critics forward;
  critic step:    each critic forward, its weight gradients and its input gradients down to
                  its first layer (the data needs none);
  every policy_delay-th update: the actor forward, critic 1 forward and its input gradients
                  down to the action (no weight gradients, losses.h), the actor's weight and
                  input gradients (down to its first layer); Adam and Polyak on the parameters.
Prints FLOP per update, the measured single-thread median time, the rate, and the share of the
core's peak: GHz * FLOP per cycle (float32: 32 with two 256-bit FMA pipes, AVX2, e.g. Zen 3; 64
with two 512-bit pipes, e.g. Sapphire Rapids).
"""
import argparse
import csv


def layers(sizes):
    return list(zip(sizes[:-1], sizes[1:]))


def products(sizes, batch, forward=True, weight_grads=False, input_grads=False, first_input_grad=False):
    total = 0
    for k, (i, o) in enumerate(layers(sizes)):
        mm = 2 * i * o * batch
        total += mm if forward else 0
        total += mm if weight_grads else 0
        total += mm if input_grads and (k > 0 or first_input_grad) else 0
    return total


def params(sizes):
    return sum(i * o + o for i, o in layers(sizes))


def td3_update_flops(obs, act, hidden, batch, policy_delay):
    actor = [obs, *hidden, act]
    critic = [obs + act, *hidden, 1]
    target = products(actor, batch) + 2 * products(critic, batch)
    critics = 2 * products(critic, batch, weight_grads=True, input_grads=True)
    actor_step = (products(actor, batch) + products(critic, batch, input_grads=True, first_input_grad=True)
                  + products(actor, batch, forward=False, weight_grads=True, input_grads=True))
    matmul = target + critics + actor_step / policy_delay
    # Adam (~10 FLOP per parameter) on both critics every update, the actor every policy_delay;
    # Polyak (3 FLOP per parameter) on the three targets every policy_delay.
    elementwise = 10 * 2 * params(critic) + (10 * params(actor) + 3 * (2 * params(critic) + params(actor))) / policy_delay
    return matmul, elementwise


def measured_ms(rl_csv, batch):
    name = f'"BM_Td3Update/batch:{batch}/threads:1/real_time_median"'
    with open(rl_csv) as f:
        for line in f:
            if line.startswith(name) or line.startswith(name.strip('"')):
                row = next(csv.reader([line]))
                return float(row[2])  # real_time, in the benchmark's unit (ms)
    raise SystemExit(f"{rl_csv}: no row {name}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rl_csv")
    ap.add_argument("--obs", type=int, default=9, help="observation size (rl_bench.cpp: 9)")
    ap.add_argument("--act", type=int, default=3)
    ap.add_argument("--hidden", type=int, nargs="+", default=[400, 300, 200, 100])
    ap.add_argument("--batch", type=int, default=100)
    ap.add_argument("--policy-delay", type=int, default=2)
    ap.add_argument("--ghz", type=float, required=True, help="the core's clock [GHz]")
    ap.add_argument("--flops-per-cycle", type=float, required=True, help="float32 FLOP per cycle per core")
    a = ap.parse_args()
    matmul, elementwise = td3_update_flops(a.obs, a.act, a.hidden, a.batch, a.policy_delay)
    ms = measured_ms(a.rl_csv, a.batch)
    rate = matmul / (ms * 1e-3) / 1e9
    peak = a.ghz * a.flops_per_cycle
    print(f"TD3 update, batch {a.batch}, networks {a.hidden}, obs {a.obs}, act {a.act}, policy delay {a.policy_delay}")
    print(f"  matrix products {matmul / 1e6:.1f} MFLOP per update (elementwise besides: {elementwise / 1e6:.1f} MFLOP)")
    print(f"  measured {ms:.2f} ms on one thread (rl.csv median) -> {rate:.1f} GFLOP/s")
    print(f"  core peak {peak:.1f} GFLOP/s ({a.ghz} GHz x {a.flops_per_cycle:g}) -> {100 * rate / peak:.0f} % of peak")


if __name__ == "__main__":
    main()
