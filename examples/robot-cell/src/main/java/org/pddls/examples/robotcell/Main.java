package org.pddls.examples.robotcell;

import java.nio.file.Path;
import org.pddls.planner.PlanningResult;
import org.pddls.resolver.ResolutionReport;

/** Runs the demonstration: each scene of {@link Scenes#demo()} re-resolved and re-planned, plans by IRI. */
public final class Main {

  private Main() {}

  public static void main(String[] args) {
    Path project = Path.of(args.length > 0 ? args[0] : ".");
    CellController controller = CellController.of(project);
    int i = 0;
    for (Scene scene : Scenes.demo()) {
      CellController.Cycle c = controller.cycle(scene);
      System.out.println("cycle " + (++i) + ": " + scene.label());
      c.resolution().addedFacts().forEach(f -> System.out.println("  knowledge: " + ResolutionReport.factText(f.atom())));
      if (c.result() instanceof PlanningResult.NoPlan none) {
        System.out.println("  no plan: " + none.explanation());
      }
      c.steps().forEach(s -> System.out.println("  " + s));
    }
  }
}
