package org.pddls.bench.control;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.pddls.bench.Samples;
import org.pddls.examples.robotcell.CellController;
import org.pddls.examples.robotcell.Scene;
import org.pddls.examples.robotcell.Scenes;

/**
 * The per-cycle latency of the robot-cell example's controller ({@code examples/robot-cell}): one warm
 * controller, its demonstration's scenes in turn, each cycle = resolve the scene (its RDF added for the call
 * only) + plan; wall time per cycle after a warm-up. Prints p50/p90/p99/max, overall and per scene.
 *
 * <p>{@code ControlLoopLatency [--cycles 1000] [--warmup 200] [--project examples/robot-cell]}
 */
public final class ControlLoopLatency {

  private ControlLoopLatency() {}

  public static void main(String[] args) {
    int cycles = 1000;
    int warmup = 200;
    Path project = Path.of(System.getProperty("pddls.root", ".")).resolve("examples/robot-cell");
    for (int i = 0; i < args.length; i++) {
      switch (args[i]) {
        case "--cycles" -> cycles = Integer.parseInt(args[++i]);
        case "--warmup" -> warmup = Integer.parseInt(args[++i]);
        case "--project" -> project = Path.of(args[++i]);
        default -> throw new IllegalArgumentException("unknown option " + args[i]
            + " (--cycles N, --warmup N, --project DIR)");
      }
    }
    long built = System.nanoTime();
    CellController controller = CellController.of(project);
    double buildMs = (System.nanoTime() - built) / 1e6;
    List<Scene> scenes = Scenes.demo();
    for (int i = 0; i < warmup; i++) {
      controller.cycle(scenes.get(i % scenes.size()));
    }
    double[] all = new double[cycles];
    Map<String, List<Double>> byScene = new LinkedHashMap<>();
    int solved = 0;
    for (int i = 0; i < cycles; i++) {
      Scene scene = scenes.get(i % scenes.size());
      long start = System.nanoTime();
      CellController.Cycle c = controller.cycle(scene);
      all[i] = System.nanoTime() - start;
      solved += c.solved() ? 1 : 0;
      byScene.computeIfAbsent(scene.label(), k -> new ArrayList<>()).add(all[i]);
    }
    System.out.printf(Locale.ROOT, "controller built (HermiT prepared) in %.0f ms; %d cycles after %d warm-up, %d with a plan%n",
        buildMs, cycles, warmup, solved);
    System.out.println("| cycles | scene | p50 | p90 | p99 | max |");
    System.out.println("|---|---|---|---|---|---|");
    row(String.valueOf(cycles), "all", new Samples(all));
    byScene.forEach((label, list) ->
        row(String.valueOf(list.size()), label, new Samples(list.stream().mapToDouble(Double::doubleValue).toArray())));
  }

  private static void row(String n, String label, Samples s) {
    System.out.printf(Locale.ROOT, "| %s | %s | %.1f ms | %.1f ms | %.1f ms | %.1f ms |%n", n, label,
        s.median() / 1e6, s.percentile(90) / 1e6, s.percentile(99) / 1e6, s.max() / 1e6);
  }
}
