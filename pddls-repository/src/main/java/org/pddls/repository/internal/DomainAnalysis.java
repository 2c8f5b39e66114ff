package org.pddls.repository.internal;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.pddls.core.model.Action;
import org.pddls.core.model.And;
import org.pddls.core.model.AndEffect;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Delete;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Effect;
import org.pddls.core.model.ForallEffect;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Imply;
import org.pddls.core.model.Modal;
import org.pddls.core.model.Not;
import org.pddls.core.model.Or;
import org.pddls.core.model.Preference;
import org.pddls.core.model.Quantified;
import org.pddls.core.model.Timed;
import org.pddls.core.model.TimedEffect;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.WhenEffect;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;

/**
 * What the catalog records of a domain, lifted to IRIs: per action the predicates it requires, adds and
 * deletes and its parameter types; the domain's declared subtype pairs and its constants' types. A name its
 * context leaves unbound gets {@link Iris#local}, so that it still matches itself across the domain.
 */
public final class DomainAnalysis {

  /** One action. {@code parameterTypes} has "" for {@code object} (any object fills it). */
  public record Skill(String name, String iri, List<String> parameterTypes, Set<String> requires,
      Set<String> adds, Set<String> deletes) {}

  public record Subtype(String type, String supertype) {}

  private final Domain domain;
  private final LinkedNames names;

  public DomainAnalysis(Domain domain, LinkedNames names) {
    this.domain = domain;
    this.names = names;
  }

  public static String predicateIri(LinkedNames names, String domainName, String predicate) {
    return names.iriOf(SymbolKind.PREDICATE, predicate)
        .orElseGet(() -> Iris.local(domainName, "predicate", predicate));
  }

  /** The type's IRI; "" for {@code object}, the root every object belongs to. */
  public static String typeIri(LinkedNames names, String domainName, String type) {
    if (type.toLowerCase(Locale.ROOT).equals("object")) {
      return names.iriOf(SymbolKind.TYPE, type).orElse("");
    }
    return names.iriOf(SymbolKind.TYPE, type).orElseGet(() -> Iris.local(domainName, "type", type));
  }

  public String domainIri() {
    return names.iriOf(SymbolKind.DOMAIN, domain.name()).orElse(null);
  }

  public List<Skill> skills() {
    List<Skill> out = new ArrayList<>();
    for (Action a : domain.actions()) {
      Set<String> requires = new LinkedHashSet<>();
      Set<String> adds = new LinkedHashSet<>();
      Set<String> deletes = new LinkedHashSet<>();
      formula(a.precondition(), requires);
      effect(a.effect(), requires, adds, deletes);
      List<String> types = new ArrayList<>();
      for (TypedName p : a.parameters()) {
        types.add(p.type() == null || p.type().names().size() != 1 ? "" : typeIri(p.type().names().get(0)));
      }
      String iri = names.iriOf(SymbolKind.ACTION, a.name())
          .orElseGet(() -> Iris.local(domain.name(), "action", a.name()));
      out.add(new Skill(a.name(), iri, types, requires, adds, deletes));
    }
    return out;
  }

  public List<Subtype> subtypes() {
    List<Subtype> out = new ArrayList<>();
    for (TypedName t : domain.types()) {
      if (t.type() == null) {
        continue;
      }
      for (String parent : t.type().names()) {
        String sub = typeIri(t.name());
        String sup = typeIri(parent);
        if (!sub.isEmpty() && !sup.isEmpty() && !sub.equals(sup)) {
          out.add(new Subtype(sub, sup));
        }
      }
    }
    return out;
  }

  /** The types of the domain's constants (objects every problem over it has). */
  public Set<String> constantTypes() {
    Set<String> out = new LinkedHashSet<>();
    for (TypedName c : domain.constants()) {
      if (c.type() != null) {
        c.type().names().forEach(n -> out.add(typeIri(n)));
      }
    }
    out.remove("");
    return out;
  }

  private String typeIri(String type) {
    return typeIri(names, domain.name(), type);
  }

  private String predicateIri(String predicate) {
    return predicateIri(names, domain.name(), predicate);
  }

  /** Every predicate a formula mentions, whatever its polarity, by IRI. */
  public static void predicates(Formula f, LinkedNames names, String domainName, Set<String> into) {
    if (f == null) {
      return;
    }
    if (f instanceof Atom a) {
      if (!a.predicate().equals("=")) {
        into.add(predicateIri(names, domainName, a.predicate()));
      }
    } else if (f instanceof Not n) {
      predicates(n.operand(), names, domainName, into);
    } else if (f instanceof And a) {
      a.operands().forEach(o -> predicates(o, names, domainName, into));
    } else if (f instanceof Or o) {
      o.operands().forEach(x -> predicates(x, names, domainName, into));
    } else if (f instanceof Imply i) {
      predicates(i.antecedent(), names, domainName, into);
      predicates(i.consequent(), names, domainName, into);
    } else if (f instanceof Quantified q) {
      predicates(q.body(), names, domainName, into);
    } else if (f instanceof Preference p) {
      predicates(p.body(), names, domainName, into);
    } else if (f instanceof Timed t) {
      predicates(t.body(), names, domainName, into);
    } else if (f instanceof Modal m) {
      m.operands().forEach(o -> predicates(o, names, domainName, into));
    }
  }

  private void formula(Formula f, Set<String> into) {
    predicates(f, names, domain.name(), into);
  }

  private void effect(Effect e, Set<String> requires, Set<String> adds, Set<String> deletes) {
    if (e == null) {
      return;
    }
    if (e instanceof Atom a) {
      adds.add(predicateIri(a.predicate()));
    } else if (e instanceof Delete d) {
      deletes.add(predicateIri(d.atom().predicate()));
    } else if (e instanceof AndEffect a) {
      a.effects().forEach(x -> effect(x, requires, adds, deletes));
    } else if (e instanceof ForallEffect f) {
      effect(f.effect(), requires, adds, deletes);
    } else if (e instanceof WhenEffect w) {
      formula(w.condition(), requires);
      effect(w.effect(), requires, adds, deletes);
    } else if (e instanceof TimedEffect t) {
      effect(t.effect(), requires, adds, deletes);
    }
  }
}
