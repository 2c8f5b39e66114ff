package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.List;

/**
 * Splits a lifted conjunction on its disjunctions, for the rules of the relaxed reachability: each
 * clause's positive atoms and equalities then bind parameters (as Fast Downward's translator does by
 * splitting before its Datalog program). Existentials inside disjuncts are lifted into the clause.
 * Anything else stays as an opaque conjunct the rules ignore.
 */
final class SchemaDnf {

  /** One clause: its conjuncts and the slots of existentials it lifted. */
  record Clause(List<SchemaFormula> conjuncts, List<Integer> lifted) {}

  static final int LIMIT = 64;

  private SchemaDnf() {}

  /** The clauses, or a single clause without the disjunctions when there would be more than LIMIT. */
  static List<Clause> of(List<SchemaFormula> conjuncts) {
    List<Clause> product = List.of(new Clause(List.of(), List.of()));
    for (SchemaFormula c : conjuncts) {
      List<Clause> options = options(c);
      if (options == null || product.size() * options.size() > LIMIT) {
        return List.of(new Clause(conjuncts, List.of()));
      }
      List<Clause> next = new ArrayList<>();
      for (Clause a : product) {
        for (Clause b : options) {
          List<SchemaFormula> cs = new ArrayList<>(a.conjuncts());
          cs.addAll(b.conjuncts());
          List<Integer> ls = new ArrayList<>(a.lifted());
          ls.addAll(b.lifted());
          next.add(new Clause(cs, ls));
        }
      }
      product = next;
    }
    return product;
  }

  private static List<Clause> options(SchemaFormula f) {
    if (f instanceof SchemaFormula.Junction j && !j.conjunction()) {
      List<Clause> out = new ArrayList<>();
      for (SchemaFormula part : j.parts()) {
        List<Integer> lifted = new ArrayList<>();
        List<Clause> sub = of(Conjuncts.of(part, lifted));
        if (sub.size() > LIMIT) {
          return null;
        }
        for (Clause s : sub) {
          List<Integer> ls = new ArrayList<>(lifted);
          ls.addAll(s.lifted());
          out.add(new Clause(s.conjuncts(), ls));
        }
        if (out.size() > LIMIT) {
          return null;
        }
      }
      return out;
    }
    return List.of(new Clause(List.of(f), List.of()));
  }
}
