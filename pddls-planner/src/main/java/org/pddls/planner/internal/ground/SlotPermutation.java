package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.List;

/** Renames the variable slots of a schema (slot s becomes {@code map[s]}). */
final class SlotPermutation {

  private final int[] map;

  SlotPermutation(int[] map) {
    this.map = map;
  }

  <T> T[] apply(T[] bySlot) {
    T[] out = bySlot.clone();
    for (int s = 0; s < map.length; s++) {
      out[map[s]] = bySlot[s];
    }
    return out;
  }

  int[] args(int[] args) {
    int[] out = args.clone();
    for (int i = 0; i < out.length; i++) {
      if (SchemaFormula.isSlot(out[i])) {
        out[i] = SchemaFormula.slotArg(map[SchemaFormula.slotOf(out[i])]);
      }
    }
    return out;
  }

  int[] slots(int[] slots) {
    int[] out = new int[slots.length];
    for (int i = 0; i < out.length; i++) {
      out[i] = map[slots[i]];
    }
    return out;
  }

  SchemaFormula apply(SchemaFormula f) {
    if (f instanceof SchemaFormula.Lit l) {
      return new SchemaFormula.Lit(l.predicate(), args(l.args()), l.positive());
    } else if (f instanceof SchemaFormula.Eq e) {
      int[] a = args(new int[] {e.left(), e.right()});
      return new SchemaFormula.Eq(a[0], a[1], e.positive());
    } else if (f instanceof SchemaFormula.Junction j) {
      return new SchemaFormula.Junction(j.conjunction(), j.parts().stream().map(this::apply).toList());
    } else if (f instanceof SchemaFormula.Quant q) {
      return new SchemaFormula.Quant(q.universal(), slots(q.slots()), apply(q.body()));
    } else if (f instanceof SchemaFormula.NumCmp c) {
      return new SchemaFormula.NumCmp(c.comparator(), apply(c.left()), apply(c.right()));
    }
    return f;
  }

  SchemaExpr apply(SchemaExpr e) {
    if (e instanceof SchemaExpr.Fun f) {
      return new SchemaExpr.Fun(f.function(), args(f.args()));
    } else if (e instanceof SchemaExpr.Op o) {
      return new SchemaExpr.Op(o.operator(), apply(o.left()), apply(o.right()));
    }
    return e;
  }

  EffectSchema apply(EffectSchema e) {
    List<EffectSchema.Update> updates = new ArrayList<>();
    for (EffectSchema.Update u : e.updates()) {
      updates.add(new EffectSchema.Update(u.kind(), (SchemaExpr.Fun) apply(u.target()), apply(u.value())));
    }
    return new EffectSchema(
        slots(e.forallSlots()), apply(e.condition()),
        e.adds().stream().map(l -> (SchemaFormula.Lit) apply(l)).toList(),
        e.deletes().stream().map(l -> (SchemaFormula.Lit) apply(l)).toList(),
        updates);
  }
}
