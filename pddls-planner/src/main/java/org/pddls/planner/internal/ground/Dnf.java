package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/** Disjunctive normal form of ground formulas, bounded so that a blow-up is detected, not suffered. */
final class Dnf {

  private Dnf() {}

  /** The clauses (empty list: false), or null when there would be more than {@code limit}. */
  static List<Clause> of(GroundFormula f, int limit) {
    if (f instanceof GroundFormula.Const c) {
      return c.value() ? List.of(Clause.TRUE) : List.of();
    } else if (f instanceof GroundFormula.Lit l) {
      return List.of(Clause.of(l));
    } else if (f instanceof GroundFormula.Num n) {
      return List.of(Clause.of(n.condition()));
    }
    GroundFormula.Junction j = (GroundFormula.Junction) f;
    if (!j.conjunction()) {
      Set<Clause> out = new LinkedHashSet<>();
      for (GroundFormula part : j.parts()) {
        List<Clause> clauses = of(part, limit);
        if (clauses == null) {
          return null;
        }
        out.addAll(clauses);
        if (out.size() > limit) {
          return null;
        }
      }
      return new ArrayList<>(out);
    }
    List<Clause> product = List.of(Clause.TRUE);
    for (GroundFormula part : j.parts()) {
      List<Clause> clauses = of(part, limit);
      if (clauses == null) {
        return null;
      }
      Set<Clause> next = new LinkedHashSet<>();
      for (Clause a : product) {
        for (Clause b : clauses) {
          Clause c = a.and(b);
          if (c != null) {
            next.add(c);
            if (next.size() > limit) {
              return null;
            }
          }
        }
      }
      if (next.isEmpty()) {
        return List.of();
      }
      product = new ArrayList<>(next);
    }
    return product;
  }
}
