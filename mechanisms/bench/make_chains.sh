#!/usr/bin/env bash
# Writes chain_N.yaml for N = 2 ... 10: planar N-link serial chains with relative joint angles,
# the generation benchmark's inputs (issue #6). Run from this folder; the files are committed.
set -euo pipefail
for n in $(seq 2 10); do
  {
    echo "mechanism: chain_$n"
    echo "summary: Planar $n-link serial chain with relative joint angles (generation benchmark)"
    echo "parameters:"
    for i in $(seq 1 "$n"); do
      echo "  l$i: 0.2"
      echo "  lg$i: 0.1"
      echo "  m$i: 1.0"
      echo "  J$i: 0.004"
    done
    echo "  g: 9.81"
    echo "gravity: [0, -g]"
    echo "subsystems:"
    echo "  arm:"
    echo -n "    coordinates: ["
    for i in $(seq 1 "$n"); do echo -n "q$i"; [ "$i" -lt "$n" ] && echo -n ", "; done
    echo "]"
    echo "    frames:"
    echo "      B1: {parent: ground, angle: q1, origin: [0, 0]}"
    for i in $(seq 2 "$n"); do echo "      B$i: {parent: B$((i - 1)), angle: q$i, origin: [l$((i - 1)), 0]}"; done
    echo "    bodies:"
    for i in $(seq 1 "$n"); do echo "      link$i: {frame: B$i, mass: m$i, com: [lg$i, 0], inertia: J$i}"; done
    echo "    points:"
    echo "      tip: {frame: B$n, at: [l$n, 0]}"
    echo -n "actuators: {"
    for i in $(seq 1 "$n"); do echo -n "tau$i: q$i"; [ "$i" -lt "$n" ] && echo -n ", "; done
    echo "}"
  } > "chain_$n.yaml"
done
