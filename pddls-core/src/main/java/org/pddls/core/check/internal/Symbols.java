package org.pddls.core.check.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.TypeHierarchy;
import org.pddls.core.model.TypedName;

/**
 * What a domain (and, for a problem, its objects) declares, keyed case-insensitively. Filled first-wins, so
 * a duplicate never hides the declaration the user wrote first; duplicates are reported by the checkers.
 * What the type checks of arguments need is computed here once per declaration, which keeps the work per
 * atom of a large {@code :init} to a few hash lookups and no allocation.
 */
final class Symbols {

  /**
   * A predicate or function with the type keys of its parameters; {@code checked[i]} says whether an
   * argument can mismatch parameter {@code i} at all (its type is declared and is not {@code object}).
   */
  record Signature(
      String name, List<TypedName> parameters, List<List<String>> parameterTypes, boolean[] checked) {

    int arity() {
      return parameters.size();
    }
  }

  /**
   * A constant or object: every type it was declared with (benchmarks declare some twice) and, when they
   * are all declared, every type it belongs to (its types and their ancestors); otherwise {@code null}.
   */
  record NamedObject(String name, List<String> typeKeys, Set<String> belongsTo) {}

  private final TypeHierarchy types;
  private final Map<String, Signature> predicates = new HashMap<>();
  private final Map<String, Signature> functionSignatures = new HashMap<>();
  private final Map<String, FunctionDeclaration> functions = new HashMap<>();
  private final Map<String, NamedObject> objects = new HashMap<>();

  Symbols(TypeHierarchy types) {
    this.types = types;
  }

  Signature predicate(String name) {
    return predicates.get(PddlNames.key(name));
  }

  Signature functionSignature(String name) {
    return functionSignatures.get(PddlNames.key(name));
  }

  FunctionDeclaration function(String name) {
    return functions.get(PddlNames.key(name));
  }

  NamedObject object(String name) {
    return objects.get(PddlNames.key(name));
  }

  void addPredicate(PredicateDeclaration p) {
    predicates.putIfAbsent(PddlNames.key(p.name()), signature(p.name(), p.parameters()));
  }

  void addFunction(FunctionDeclaration f) {
    String key = PddlNames.key(f.name());
    if (functions.putIfAbsent(key, f) == null) {
      functionSignatures.put(key, signature(f.name(), f.parameters()));
    }
  }

  /** Adds a constant or object; a second declaration adds its type to the first. */
  void addObject(TypedName o) {
    String key = PddlNames.key(o.name());
    NamedObject known = objects.get(key);
    List<String> keys = new ArrayList<>(known == null ? List.of() : known.typeKeys());
    TypeHierarchy.keys(o.type()).stream().filter(t -> !keys.contains(t)).forEach(keys::add);
    Set<String> belongsTo = null;
    if (types.allDeclared(keys)) {
      belongsTo = new HashSet<>();
      for (String t : keys) {
        belongsTo.add(t);
        belongsTo.addAll(types.ancestors(t));
      }
    }
    objects.put(key, new NamedObject(known == null ? o.name() : known.name(), List.copyOf(keys), belongsTo));
  }

  private Signature signature(String name, List<TypedName> parameters) {
    List<List<String>> parameterTypes = new ArrayList<>(parameters.size());
    boolean[] checked = new boolean[parameters.size()];
    for (int i = 0; i < parameters.size(); i++) {
      List<String> keys = TypeHierarchy.keys(parameters.get(i).type());
      parameterTypes.add(keys);
      checked[i] = types.allDeclared(keys) && !keys.contains(TypeHierarchy.OBJECT);
    }
    return new Signature(name, parameters, parameterTypes, checked);
  }
}
