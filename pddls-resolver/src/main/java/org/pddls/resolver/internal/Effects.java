package org.pddls.resolver.internal;

import java.util.HashSet;
import java.util.Set;
import org.pddls.core.model.Action;
import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Delete;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.Effect;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Structure;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.WhenEffect;

/** Which predicates the domain's actions add or delete: facts of those are dynamic, the others static. */
final class Effects {
  private Effects() {}

  /** Lower-case predicate names that some action's effect adds or deletes. */
  static Set<String> changedPredicates(Domain domain) {
    Set<String> out = new HashSet<>();
    for (Structure s : domain.structures()) {
      if (s instanceof Action a) {
        collect(a.effect(), out);
      } else if (s instanceof DurativeAction d) {
        collect(d.effect(), out);
      }
    }
    return out;
  }

  private static void collect(Effect e, Set<String> out) {
    if (e instanceof Atom a) {
      out.add(PddlNames.key(a.predicate()));
    } else if (e instanceof Delete d) {
      out.add(PddlNames.key(d.atom().predicate()));
    } else if (e instanceof AndEffect a) {
      a.effects().forEach(x -> collect(x, out));
    } else if (e instanceof ForallEffect f) {
      collect(f.effect(), out);
    } else if (e instanceof WhenEffect w) {
      collect(w.effect(), out);
    } else if (e instanceof TimedEffect t) {
      collect(t.effect(), out);
    }
  }
}
