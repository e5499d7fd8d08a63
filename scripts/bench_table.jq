# The benchmark table of docs/performance.md from Google Benchmark's JSON (scripts/bench.sh).
def median(name): [.benchmarks[] | select(.run_name == name and .aggregate_name == "median")][0];
  def ns(name): median(name).cpu_time as $t | (median(name).time_unit) as $u
    | if $u == "ms" then $t * 1e6 elif $u == "us" then $t * 1e3 else $t end;
  def show(x): if x >= 1e6 then "\((x / 1e6 * 100 | round) / 100) ms" elif x >= 1e4 then "\((x / 1e3 * 10 | round) / 10) µs" else "\((x * 10 | round) / 10) ns" end;
  def ratio(a; b): ((a / b) * 100 | round) / 100;
  . as $r
  | "machine: \(.context.num_cpus) × \(.context.mhz_per_cpu) MHz, \(.context.date), load \(.context.load_avg | map(. * 100 | round / 100) | join(" "))",
    "",
    "| benchmark | median (CPU) | ratio |",
    "|---|---|---|",
    ( [.benchmarks[] | select(.aggregate_name == "median") | .run_name] | unique | sort | .[] as $n
      | "| `\($n)` | \(show($r | ns($n))) | " +
        ( if $n == "rr/forward_dynamics/generated" or $n == "rr/forward_dynamics/generated_folded" then
            "\(ratio($r | ns($n); $r | ns("rr/forward_dynamics/closed_form")))× the closed form; MuJoCo \(ratio($r | ns("rr/forward_dynamics/mujoco"); $r | ns($n)))× slower"
          elif $n == "delta/forward_dynamics/generated" then
            "MuJoCo \(ratio($r | ns("delta/forward_dynamics/mujoco"); $r | ns($n)))× slower"
          elif $n == "delta_rods/forward_dynamics/generated" then
            "MuJoCo \(ratio($r | ns("delta_rods/forward_dynamics/mujoco"); $r | ns($n)))× slower"
          elif ($n | startswith("five_bar/forward_dynamics/generated")) then
            "MuJoCo \(ratio($r | ns("five_bar/forward_dynamics/mujoco"); $r | ns($n)))× slower"
          elif ($n | test("five_bar/(inverse_dynamics|smc_step|rk4_step)")) then
            "\(ratio($r | ns($n); $r | ns("five_bar/forward_dynamics/generated_model_interface")))× forward dynamics (Model interface), \(ratio($r | ns($n); $r | ns("five_bar/forward_dynamics/generated")))× (fixed size)"
          elif ($n | test("chain_(6|8|10)/generate$")) then
            ($r | median($n)) as $m | "\($m.operations) operations, \($m.ratio_to_sympy * 100 | round / 100)× SymPy's \($m.sympy_operations)"
          elif ($n | test("/generate$")) then "\($r | median($n) | .operations) operations"
          else "" end ) + " |" )
