package org.pddls.resolver.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Action;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Structure;
import org.pddls.core.model.TypedName;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.NameKey;
import org.pddls.jena.context.SymbolKind;
import org.pddls.resolver.Unification;

/**
 * Merges one or more domains into one and unifies their names: symbols of one kind bound to the same IRI, or
 * to IRIs the knowledge proves equivalent, get the name met first (domains in the order given, primary first;
 * within a domain, declaration order). A name met again with a different IRI, or a predicate or function met
 * again with another arity, is a conflict: an error at the later declaration naming the earlier one.
 */
public final class DomainMerger {

  /** The merged domain, the renaming of each input domain, the IRIs of the output names. */
  public record Merged(Domain domain, List<Renaming> renamings, Map<NameKey, String> bindings,
      List<Unification> unifications) {}

  /** One symbol as first met: its output name, IRI, arity and where it was declared. */
  private record Symbol(String name, String iri, int arity, SourceSpan span) {}

  private final Equivalences equivalences;
  private final ErrorHandler handler;
  private final Map<SymbolKind, Map<String, Symbol>> byName = new HashMap<>();
  private final Map<SymbolKind, Map<String, Symbol>> byIri = new HashMap<>();
  /** Per kind and output name: every name and IRI that became it, for the report. */
  private final Map<SymbolKind, Map<String, Set<String>>> namesOf = new LinkedHashMap<>();
  private final Map<SymbolKind, Map<String, Set<String>>> irisOf = new LinkedHashMap<>();
  private final Map<NameKey, String> bindings = new LinkedHashMap<>();

  public DomainMerger(Equivalences equivalences, ErrorHandler handler) {
    this.equivalences = equivalences;
    this.handler = handler;
  }

  /** @param domains primary first; {@code names.get(i)} are the IRIs of {@code domains.get(i)} */
  public Merged merge(List<Domain> domains, List<LinkedNames> names) {
    List<Renaming> renamings = new ArrayList<>();
    for (int i = 0; i < domains.size(); i++) {
      renamings.add(declare(domains.get(i), names.get(i)));
    }
    Domain primary = domains.get(0);
    Domain.Builder out = primary.toBuilder().context(null);
    Set<String> requirements = new LinkedHashSet<>();
    Map<String, TypedName> types = new LinkedHashMap<>();
    Map<String, TypedName> constants = new LinkedHashMap<>();
    Map<String, PredicateDeclaration> predicates = new LinkedHashMap<>();
    Map<String, FunctionDeclaration> functions = new LinkedHashMap<>();
    Map<String, Structure> structures = new LinkedHashMap<>();
    for (int i = 0; i < domains.size(); i++) {
      Domain d = domains.get(i);
      Renaming r = renamings.get(i);
      d.requirements().forEach(q -> requirements.add(q.toLowerCase(Locale.ROOT)));
      d.types().forEach(t -> putFirst(types, r.typeDeclaration(t).name(), r.typeDeclaration(t)));
      d.constants().forEach(c -> putFirst(constants, r.object(c).name(), r.object(c)));
      d.predicates().forEach(p -> putFirst(predicates, r.predicate(p).name(), r.predicate(p)));
      d.functions().forEach(f -> putFirst(functions, r.function(f).name(), r.function(f)));
      for (Structure s : d.structures()) {
        Structure renamed = r.structure(s);
        String key = PddlNames.key(renamed instanceof DerivedPredicate dp ? "derived " + dp.predicate() : renamed.name());
        Structure first = structures.putIfAbsent(key, renamed);
        if (first != null && !first.equals(renamed) && !(renamed instanceof DerivedPredicate)) {
          handler.report(Diagnostic.warning(s.span(), "resolve-action-kept",
              "action " + renamed.name() + " is defined differently at " + where(first.span())
                  + "; the first definition is kept",
              "bind different actions to different IRIs"));
        } else if (first != null && renamed instanceof DerivedPredicate && !first.equals(renamed)) {
          structures.put(key + "#" + structures.size(), renamed);
        }
      }
    }
    requirements.remove(":semantics");
    Domain merged = out.requirements(List.copyOf(requirements))
        .types(List.copyOf(types.values()))
        .constants(List.copyOf(constants.values()))
        .predicates(List.copyOf(predicates.values()))
        .functions(List.copyOf(functions.values()))
        .structures(List.copyOf(structures.values()))
        .constraints(renamings.get(0).formula(primary.constraints()))
        .build();
    return new Merged(merged, renamings, bindings, unifications());
  }

  private static <T> void putFirst(Map<String, T> map, String name, T value) {
    map.putIfAbsent(PddlNames.key(name), value);
  }

  private Renaming declare(Domain d, LinkedNames names) {
    Renaming r = new Renaming();
    for (TypedName t : d.types()) {
      declare(SymbolKind.TYPE, t.name(), names.iriOf(SymbolKind.TYPE, t.name()), -1, t.span(), r);
    }
    for (TypedName c : d.constants()) {
      declare(SymbolKind.CONSTANT, c.name(), names.iriOf(SymbolKind.CONSTANT, c.name()), -1, c.span(), r);
    }
    for (PredicateDeclaration p : d.predicates()) {
      declare(SymbolKind.PREDICATE, p.name(), names.iriOf(SymbolKind.PREDICATE, p.name()), p.arity(), p.span(), r);
    }
    for (FunctionDeclaration f : d.functions()) {
      declare(SymbolKind.FUNCTION, f.name(), names.iriOf(SymbolKind.FUNCTION, f.name()), f.parameters().size(),
          f.span(), r);
    }
    for (Structure s : d.structures()) {
      if (s instanceof Action || s instanceof DurativeAction) {
        declare(SymbolKind.ACTION, s.name(), names.iriOf(SymbolKind.ACTION, s.name()), -1, s.span(), r);
      }
    }
    return r;
  }

  private void declare(SymbolKind kind, String name, Optional<String> iri, int arity, SourceSpan span, Renaming r) {
    Map<String, Symbol> names = byName.computeIfAbsent(kind, k -> new HashMap<>());
    Map<String, Symbol> iris = byIri.computeIfAbsent(kind, k -> new HashMap<>());
    String key = PddlNames.key(name);
    String canonical = iri.map(equivalences::canonical).orElse(null);
    Symbol sameName = names.get(key);
    Symbol sameIri = canonical == null ? null : iris.get(canonical);
    if (sameName != null && sameName != sameIri && sameName.iri() != null && canonical != null) {
      conflict(kind, name, span, sameName, "is bound to <" + iri.get() + ">, but to <" + sameName.iri() + ">");
      return;
    }
    Symbol target = sameIri != null ? sameIri : sameName;
    if (target == null) {
      target = new Symbol(name, iri.orElse(null), arity, span);
      names.put(key, target);
      if (canonical != null) {
        iris.put(canonical, target);
      }
    } else if (target.arity() != arity) {
      conflict(kind, name, span, target, "takes " + arity + " argument(s), but " + target.name() + " takes "
          + target.arity());
      return;
    } else if (target.iri() == null && canonical != null) {
      // The name met first had no IRI: it takes this one.
      target = new Symbol(target.name(), iri.get(), arity, target.span());
      names.put(PddlNames.key(target.name()), target);
      iris.put(canonical, target);
    }
    names.putIfAbsent(key, target);
    r.put(kind, name, target.name());
    namesOf.computeIfAbsent(kind, k -> new LinkedHashMap<>())
        .computeIfAbsent(target.name(), k -> new LinkedHashSet<>()).add(name);
    iri.ifPresent(i -> {
      irisOf.computeIfAbsent(kind, k -> new LinkedHashMap<>())
          .computeIfAbsent(target(kind, name, r), k -> new LinkedHashSet<>()).add(i);
      bindings.putIfAbsent(new NameKey(kind, r.name(kind, name)), i);
    });
  }

  private static String target(SymbolKind kind, String name, Renaming r) {
    return r.name(kind, name);
  }

  private void conflict(SymbolKind kind, String name, SourceSpan span, Symbol first, String what) {
    handler.report(Diagnostic.error(span, "resolve-conflict",
        kind.name().toLowerCase(Locale.ROOT) + " " + name + " " + what + " as declared at " + where(first.span()),
        "rename one of them, or bind both to the same IRI"));
  }

  static String where(SourceSpan s) {
    return (s.file() == null ? "<input>" : s.file()) + ":" + s.line() + ":" + s.column();
  }

  private List<Unification> unifications() {
    List<Unification> out = new ArrayList<>();
    namesOf.forEach((kind, byTarget) -> byTarget.forEach((target, sources) -> {
      Set<String> distinct = new LinkedHashSet<>();
      sources.forEach(s -> {
        if (distinct.stream().noneMatch(d -> PddlNames.same(d, s))) {
          distinct.add(s);
        }
      });
      if (distinct.size() > 1) {
        List<String> iris = List.copyOf(irisOf.getOrDefault(kind, Map.of()).getOrDefault(target, Set.of()));
        String reason = iris.size() <= 1 ? "same IRI"
            : iris.stream().map(equivalences::reason).filter(x -> x != null).findFirst().orElse("equivalent IRIs");
        out.add(new Unification(kind.name().toLowerCase(Locale.ROOT), target, List.copyOf(distinct), iris, reason));
      }
    }));
    return out;
  }
}
