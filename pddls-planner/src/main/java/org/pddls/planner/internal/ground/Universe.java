package org.pddls.planner.internal.ground;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.pddls.core.model.Domain;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypeHierarchy;
import org.pddls.core.model.TypedName;
import org.pddls.planner.PlanningException;
import org.pddls.planner.internal.Deadline;

/**
 * The names of a task as ints: objects (domain constants and problem objects), the objects of each type
 * (through the type hierarchy, {@code object} holding all), predicates and functions. PDDL names are
 * case-insensitive, so lookups ignore case while printing keeps the declared spelling.
 */
final class Universe {

  private final List<String> objectNames = new ArrayList<>();
  private final Map<String, Integer> objectIds = new HashMap<>();
  private final Map<String, BitSet> typeMembers = new HashMap<>();
  private final List<String> predicateNames = new ArrayList<>();
  private final List<Integer> predicateArities = new ArrayList<>();
  private final Map<String, Integer> predicateIds = new HashMap<>();
  private final List<String> functionNames = new ArrayList<>();
  private final Map<String, Integer> functionIds = new HashMap<>();

  Universe(Domain domain, Problem problem) {
    this(domain, problem, Deadline.none());
  }

  /** Every object is a step of the call's {@code deadline}: a problem of millions is read only until it. */
  Universe(Domain domain, Problem problem, Deadline deadline) {
    TypeHierarchy hierarchy = TypeHierarchy.of(domain);
    Map<String, List<Type>> declared = new HashMap<>();
    List<TypedName> all = new ArrayList<>(domain.constants());
    all.addAll(problem.objects());
    for (TypedName object : all) {
      deadline.check();
      String k = PddlNames.key(object.name());
      if (!objectIds.containsKey(k)) {
        objectIds.put(k, objectNames.size());
        objectNames.add(object.name());
      }
      declared.computeIfAbsent(k, x -> new ArrayList<>()).add(object.type());
    }
    for (TypedName object : all) {
      deadline.check();
      int id = objectIds.get(PddlNames.key(object.name()));
      Set<String> types = new LinkedHashSet<>();
      types.add(TypeHierarchy.OBJECT);
      if (object.type() != null) {
        for (String name : object.type().names()) {
          types.addAll(hierarchy.selfAndAncestors(name));
        }
      }
      for (String t : types) {
        typeMembers.computeIfAbsent(t, x -> new BitSet()).set(id);
      }
    }
    for (PredicateDeclaration p : domain.predicates()) {
      predicate(p.name(), p.arity());
    }
    for (FunctionDeclaration f : domain.functions()) {
      function(f.name());
    }
  }


  String objectName(int id) {
    return objectNames.get(id);
  }

  int object(String name) {
    Integer id = objectIds.get(PddlNames.key(name));
    if (id == null) {
      throw new PlanningException("undeclared object or constant '" + name + "'");
    }
    return id;
  }

  /** The objects of a type ({@code null}: no type given, i.e. {@code object}); empty for an unknown type. */
  BitSet objectsOf(Type type) {
    BitSet result = new BitSet();
    if (type == null) {
      result.set(0, objectNames.size());
      return result;
    }
    for (String name : type.names()) {
      String k = PddlNames.key(name);
      if (k.equals("object")) {
        result.set(0, objectNames.size());
      } else {
        BitSet members = typeMembers.get(k);
        if (members != null) {
          result.or(members);
        }
      }
    }
    return result;
  }

  int predicate(String name, int arity) {
    String k = PddlNames.key(name);
    Integer id = predicateIds.get(k);
    if (id == null) {
      id = predicateNames.size();
      predicateIds.put(k, id);
      predicateNames.add(name);
      predicateArities.add(arity);
    } else if (predicateArities.get(id) != arity) {
      throw new PlanningException(
          "predicate '" + name + "' is used with " + arity + " arguments but has "
              + predicateArities.get(id));
    }
    return id;
  }

  int predicateCount() {
    return predicateNames.size();
  }

  String predicateName(int id) {
    return predicateNames.get(id);
  }

  int function(String name) {
    return functionIds.computeIfAbsent(PddlNames.key(name), k -> {
      functionNames.add(name);
      return functionNames.size() - 1;
    });
  }

  /** -1 when the function is not declared (e.g. total-cost of a domain that does not use it). */
  int findFunction(String name) {
    return functionIds.getOrDefault(PddlNames.key(name), -1);
  }

  String functionName(int id) {
    return functionNames.get(id);
  }

  int functionCount() {
    return functionNames.size();
  }
}
