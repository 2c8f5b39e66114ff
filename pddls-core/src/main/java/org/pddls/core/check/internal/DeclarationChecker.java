package org.pddls.core.check.internal;

import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.diag.StageClock;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypedName;

/** Checks the declaring sections and typed lists: types used, duplicates, the {@code :typing} requirement. */
final class DeclarationChecker {

  private static final String NUMBER = "number";

  private final Pass pass;

  DeclarationChecker(Pass pass) {
    this.pass = pass;
  }

  /** {@code :types}: duplicates, a type named {@code number}, cycles. */
  void types(List<TypedName> types) {
    if (types.isEmpty()) {
      return;
    }
    pass.require(types.get(0).span(), ":types", Requirements.TYPING);
    Set<String> seen = new HashSet<>();
    for (TypedName t : types) {
      String key = PddlNames.key(t.name());
      if (key.equals(NUMBER)) {
        pass.report.quirk(
            t.span(),
            "type-named-number",
            "type named number: number is the type of numeric fluents",
            "rename the type");
      }
      if (!seen.add(key)) {
        pass.report.error(
            t.span(),
            "duplicate-declaration",
            "type " + t.name() + " declared twice",
            "remove the second declaration, or give all parents in one (either ...)");
      }
    }
    Set<String> onCycle = pass.types.typesOnCycles();
    Set<String> cycleReported = new HashSet<>();
    for (TypedName t : types) {
      String key = PddlNames.key(t.name());
      if (onCycle.contains(key) && cycleReported.add(key)) {
        pass.report.error(
            t.span(),
            "type-cycle",
            "type " + t.name() + " is its own ancestor",
            "break the cycle in :types");
      }
    }
  }

  /**
   * {@code :constants} or {@code :objects}. A name declared twice is a known benchmark quirk (the second
   * declaration's types are added to the first's); {@code earlier} holds names declared before this list,
   * such as the domain's constants when checking a problem's objects.
   */
  void objects(List<TypedName> objects, String section, Map<String, SourceSpan> earlier) {
    objects(objects, section, earlier, StageClock.of("checking " + section, SourceSpan.NONE));
  }

  void objects(List<TypedName> objects, String section, Map<String, SourceSpan> earlier, StageClock clock) {
    for (TypedName o : objects) {
      clock.tick();
      typeOf(o);
      if (earlier.putIfAbsent(PddlNames.key(o.name()), o.span()) != null) {
        pass.report.quirk(
            o.span(),
            "duplicate-declaration",
            o.name() + " declared twice (again in " + section + ")",
            "declare each object once, with one type");
      }
    }
  }

  void predicates(List<PredicateDeclaration> predicates) {
    Map<String, SourceSpan> seen = new HashMap<>();
    for (PredicateDeclaration p : predicates) {
      duplicate(seen, p.name(), p.span(), "predicate");
      typedList(p.parameters(), "parameter");
    }
  }

  void functions(List<FunctionDeclaration> functions) {
    Map<String, SourceSpan> seen = new HashMap<>();
    for (FunctionDeclaration f : functions) {
      duplicate(seen, f.name(), f.span(), "function");
      typedList(f.parameters(), "parameter");
      if (f.isNumeric()) {
        pass.require(
            f.span(),
            "numeric function " + f.name(),
            Requirements.NUMERIC_FLUENTS,
            Requirements.ACTION_COSTS);
      } else {
        pass.require(f.span(), "object function " + f.name(), Requirements.OBJECT_FLUENTS);
        declaredType(f.type(), f.span());
      }
    }
  }

  /** A name declared twice in one namespace (predicates, functions, actions): an error. */
  void duplicate(Map<String, SourceSpan> seen, String name, SourceSpan span, String kind) {
    if (seen.putIfAbsent(PddlNames.key(name), span) != null) {
      pass.report.error(
          span,
          "duplicate-declaration",
          kind + " " + name + " declared twice",
          "remove or rename the second declaration");
    }
  }

  /** Parameters or quantified variables: types declared, no name twice. */
  void typedList(List<TypedName> names, String kind) {
    Set<String> seen = new HashSet<>();
    for (TypedName n : names) {
      typeOf(n);
      if (!seen.add(PddlNames.key(n.name()))) {
        pass.report.error(
            n.span(),
            "duplicate-declaration",
            kind + " " + n.name() + " declared twice in one list",
            "rename one of them");
      }
    }
  }

  private void typeOf(TypedName n) {
    if (n.type() != null) {
      pass.require(n.span(), "a typed name", Requirements.TYPING);
      declaredType(n.type(), n.span());
    }
  }

  private void declaredType(Type type, SourceSpan span) {
    for (String name : type.names()) {
      if (!pass.types.isDeclared(PddlNames.key(name))) {
        pass.report.error(
            span, "undeclared-type", "undeclared type " + name, "declare it in :types");
      }
    }
  }
}
