package org.pddls.examples.robotcell;

import java.util.List;
import java.util.stream.Collectors;

/**
 * What the cell looks like in one cycle: the pillars waiting to be inserted and the free holes. The goal of
 * a cycle is every waiting pillar inserted.
 *
 * @param label what changed, for the controller's output
 */
public record Scene(String label, List<CellObject> objects) {

  public Scene {
    objects = List.copyOf(objects);
  }

  /** The scene's RDF, as perception would produce it: each object's kind and size. */
  public String turtle() {
    return objects.stream().map(CellObject::turtle).collect(Collectors.joining());
  }

  /** The cycle's PDDLS problem over the cell's domain: names bound to the objects' IRIs. */
  public String problem(int cycle) {
    StringBuilder p = new StringBuilder("(define (problem cell-cycle-").append(cycle).append(")\n  (:context");
    p.append("\n    available - uri:cril/action/available");
    objects.forEach(o -> p.append("\n    ").append(o.name()).append(" - ").append(o.iri()));
    p.append(")\n  (:domain robot-cell)\n  (:objects");
    objects.forEach(o -> p.append(' ').append(o.name()).append(o.isPillar() ? " - pillar" : " - hole"));
    p.append(")\n  (:init");
    objects.forEach(o -> p.append(" (available ").append(o.name()).append(')'));
    p.append(")\n  (:goal (and");
    objects.stream().filter(CellObject::isPillar)
        .forEach(o -> p.append(" (not (available ").append(o.name()).append("))"));
    return p.append(")))\n").toString();
  }
}
