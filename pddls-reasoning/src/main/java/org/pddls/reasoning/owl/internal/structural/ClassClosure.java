package org.pddls.reasoning.owl.internal.structural;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import org.apache.jena.graph.Node;

/**
 * The reflexive-transitive closure of the asserted subclass edges, computed per class on first need. In the
 * fragment it is exactly HermiT's class hierarchy: D is a superclass of C iff D is reachable from C, and C
 * and D are equivalent iff each reaches the other (a cycle of {@code rdfs:subClassOf}).
 */
final class ClassClosure {

  private final Map<Node, Set<Node>> supers;
  private final Map<Node, Set<Node>> reach = new HashMap<>();

  ClassClosure(Map<Node, Set<Node>> supers) {
    this.supers = supers;
  }

  /** C and every class it reaches (owl:Thing left out). */
  Set<Node> reachable(Node c) {
    Set<Node> known = reach.get(c);
    if (known != null) {
      return known;
    }
    Set<Node> out = new LinkedHashSet<>();
    Deque<Node> todo = new ArrayDeque<>();
    todo.push(c);
    while (!todo.isEmpty()) {
      Node n = todo.pop();
      if (out.add(n)) {
        supers.getOrDefault(n, Set.of()).forEach(todo::push);
      }
    }
    reach.put(c, out);
    return out;
  }

  boolean equivalent(Node c, Node d) {
    return reachable(c).contains(d) && reachable(d).contains(c);
  }
}
