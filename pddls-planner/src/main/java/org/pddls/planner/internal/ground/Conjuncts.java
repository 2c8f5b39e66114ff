package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.List;

/** Flattens nested conjunctions, optionally lifting existentials found among them to free variables. */
final class Conjuncts {

  private Conjuncts() {}

  /** The conjuncts of {@code f}; the slots of lifted existentials go to {@code lifted} when it is not null. */
  static List<SchemaFormula> of(SchemaFormula f, List<Integer> lifted) {
    List<SchemaFormula> out = new ArrayList<>();
    collect(f, lifted, out);
    return out;
  }

  private static void collect(SchemaFormula f, List<Integer> lifted, List<SchemaFormula> out) {
    if (f instanceof SchemaFormula.Junction j && j.conjunction()) {
      for (SchemaFormula part : j.parts()) {
        collect(part, lifted, out);
      }
    } else if (lifted != null && f instanceof SchemaFormula.Quant q && !q.universal()) {
      for (int slot : q.slots()) {
        lifted.add(slot);
      }
      collect(q.body(), lifted, out);
    } else if (!(f instanceof SchemaFormula.Const c && c.value())) {
      out.add(f);
    }
  }
}
