package org.pddls.jena.context.internal;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.diag.StageClock;
import org.pddls.core.model.Action;
import org.pddls.core.model.DerivedPredicate;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Structure;
import org.pddls.core.model.TypedName;
import org.pddls.jena.context.NameKey;
import org.pddls.jena.context.SymbolKind;

/**
 * The declared names of a domain and a problem, each once per kind, in declaration order. Variables are
 * those of parameter lists (predicates, functions, actions, derived predicates); quantified variables are
 * not collected.
 */
final class NameCollector {

  private final Map<NameKey, NamedSymbol> names = new LinkedHashMap<>();

  List<NamedSymbol> names() {
    return List.copyOf(names.values());
  }

  void domain(Domain d) {
    add(SymbolKind.DOMAIN, d.name(), d.span());
    for (TypedName t : d.types()) {
      add(SymbolKind.TYPE, t.name(), t.span());
      superTypes(t, t.span());
    }
    for (TypedName c : d.constants()) {
      add(SymbolKind.CONSTANT, c.name(), c.span());
      superTypes(c, c.span());
    }
    for (PredicateDeclaration p : d.predicates()) {
      add(SymbolKind.PREDICATE, p.name(), p.span());
      parameters(p.parameters());
    }
    for (FunctionDeclaration f : d.functions()) {
      add(SymbolKind.FUNCTION, f.name(), f.span());
      parameters(f.parameters());
      if (f.type() != null && !f.isNumeric()) {
        f.type().names().forEach(n -> add(SymbolKind.TYPE, n, f.span()));
      }
    }
    for (Structure s : d.structures()) {
      if (s instanceof Action a) {
        add(SymbolKind.ACTION, a.name(), a.span());
        parameters(a.parameters());
      } else if (s instanceof DurativeAction a) {
        add(SymbolKind.ACTION, a.name(), a.span());
        parameters(a.parameters());
      } else if (s instanceof DerivedPredicate p) {
        add(SymbolKind.PREDICATE, p.predicate(), p.span());
        parameters(p.parameters());
      }
    }
  }

  void problem(Problem p) {
    add(SymbolKind.PROBLEM, p.name(), p.span());
    add(SymbolKind.DOMAIN, p.domain(), p.span());
    StageClock clock = StageClock.of("naming the objects of problem " + p.name(), SourceSpan.at(p.span().file(), 0, 0));
    for (TypedName o : p.objects()) {
      clock.tick();
      add(SymbolKind.OBJECT, o.name(), o.span());
      superTypes(o, o.span());
    }
  }

  private void parameters(List<TypedName> parameters) {
    for (TypedName v : parameters) {
      add(SymbolKind.VARIABLE, v.name(), v.span());
      superTypes(v, v.span());
    }
  }

  private void superTypes(TypedName t, SourceSpan span) {
    if (t.type() != null) {
      t.type().names().forEach(n -> add(SymbolKind.TYPE, n, span));
    }
  }

  private void add(SymbolKind kind, String name, SourceSpan span) {
    if (name != null && !name.isEmpty()) {
      names.putIfAbsent(new NameKey(kind, name), new NamedSymbol(new NameKey(kind, name), span));
    }
  }
}
