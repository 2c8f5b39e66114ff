package org.pddls.reasoning.owl.internal.structural;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.apache.jena.graph.Node;

/**
 * Applies {@link Rules} to a {@link Facts} layer until nothing new follows (semi-naive: each new fact is
 * joined once with everything known when it is taken from the queue, and a fact is known as soon as it is
 * queued, so every combination is found by the later of its facts). Throws {@link Beyond} at an
 * inconsistency or an equality; its clock throws the reasoning timeout past the call's bound.
 */
final class Closure {

  /** A chain's walk before or after {@code owl:topObjectProperty}: any individual. */
  private static final Set<Node> ANY = null;

  private sealed interface Fact permits TypeFact, EdgeFact, ValueFact {}

  private record TypeFact(Node x, Node c) implements Fact {}

  private record EdgeFact(Node p, Node x, Node y) implements Fact {}

  private record ValueFact(Node p, Node x, Node v) implements Fact {}

  private final Rules rules;
  private final Facts facts;
  private final Runnable clock;
  private final Deque<Fact> queue = new ArrayDeque<>();

  /**
   * @param clock ticked once per fact taken from the queue: the call's task clock ({@code TaskClock}), which
   *     throws the reasoning timeout past the call's bound
   */
  Closure(Rules rules, Facts facts, Runnable clock) {
    this.rules = rules;
    this.facts = facts;
    this.clock = clock;
  }

  Facts facts() {
    return facts;
  }

  void type(Node x, Node c) {
    if (facts.addType(x, c)) {
      queue.add(new TypeFact(x, c));
    }
  }

  void edge(Node p, Node x, Node y) {
    if (facts.addEdge(p, x, y)) {
      queue.add(new EdgeFact(p, x, y));
    }
  }

  void value(Node p, Node x, Node v) {
    if (facts.addValue(p, x, v)) {
      queue.add(new ValueFact(p, x, v));
    }
  }

  /** Derives everything that follows from the facts queued so far. */
  Closure run() {
    while (!queue.isEmpty()) {
      clock.run();
      Fact f = queue.poll();
      if (f instanceof TypeFact t) {
        typeFact(t.x(), t.c());
      } else if (f instanceof EdgeFact e) {
        edgeFact(e.p(), e.x(), e.y());
      } else if (f instanceof ValueFact v) {
        valueFact(v.p(), v.x(), v.v());
      }
    }
    return this;
  }

  private void typeFact(Node x, Node c) {
    for (Node d : rules.disjoint.getOrDefault(c, Set.of())) {
      if (facts.hasType(x, d)) {
        throw Beyond.inconsistency(x + " is in the disjoint classes " + c + " and " + d);
      }
    }
    rules.superClasses.getOrDefault(c, Set.of()).forEach(d -> type(x, d));
    rules.valuesOfClass.getOrDefault(c, Set.of()).forEach(v -> edge(v.property(), x, v.value()));
    rules.selfOfClass.getOrDefault(c, Set.of()).forEach(p -> edge(p, x, x));
  }

  private void edgeFact(Node p, Node x, Node y) {
    if (rules.functional.contains(p) && facts.objects(p, x).size() > 1) {
      throw Beyond.undecided(x + " has two values of the functional " + p);
    }
    rules.superProperties.getOrDefault(p, Set.of()).forEach(q -> edge(q, x, y));
    rules.inverses.getOrDefault(p, Set.of()).forEach(q -> edge(q, y, x));
    if (rules.symmetric.contains(p)) {
      edge(p, y, x);
    }
    if (rules.transitive.contains(p)) {
      List.copyOf(facts.objects(p, y)).forEach(z -> edge(p, x, z));
      List.copyOf(facts.subjects(p, x)).forEach(w -> edge(p, w, y));
    }
    rules.domains.getOrDefault(p, Set.of()).forEach(c -> type(x, c));
    rules.ranges.getOrDefault(p, Set.of()).forEach(c -> type(y, c));
    var byValue = rules.classesOfValue.get(p);
    if (byValue != null) {
      byValue.getOrDefault(y, Set.of()).forEach(c -> type(x, c));
    }
    if (x.equals(y)) {
      rules.classesOfSelf.getOrDefault(p, Set.of()).forEach(c -> type(x, c));
    }
    for (Rules.Link link : rules.linksOf.getOrDefault(p, List.of())) {
      chain(link.chain(), link.position(), x, y);
    }
  }

  private void valueFact(Node p, Node x, Node v) {
    if (rules.functional.contains(p) && facts.values(p, x).size() > 1) {
      throw Beyond.undecided(x + " has two values of the functional " + p + " (equal or not, HermiT decides)");
    }
    for (Node datatype : rules.dataRanges.getOrDefault(p, Set.of())) {
      if (!DataRanges.holds(datatype, v)) {
        throw Beyond.undecided(v + " is not of the range " + datatype + " of " + p);
      }
    }
    rules.superProperties.getOrDefault(p, Set.of()).forEach(q -> value(q, x, v));
    rules.domains.getOrDefault(p, Set.of()).forEach(c -> type(x, c));
  }

  /** The chain's conclusions that use the new edge {@code p(x, y)} at {@code position}. */
  private void chain(Rules.Chain chain, int position, Node x, Node y) {
    List<Node> links = chain.links();
    Set<Node> starts = Set.of(x);
    for (int k = position - 1; k >= 0 && (starts == ANY || !starts.isEmpty()); k--) {
      starts = step(links.get(k), starts, false);
    }
    Set<Node> ends = Set.of(y);
    for (int k = position + 1; k < links.size() && (ends == ANY || !ends.isEmpty()); k++) {
      ends = step(links.get(k), ends, true);
    }
    if (starts == ANY || ends == ANY) {
      throw new IllegalStateException("a chain may not start or end with owl:topObjectProperty: " + chain);
    }
    for (Node s : List.copyOf(starts)) {
      for (Node e : List.copyOf(ends)) {
        edge(chain.property(), s, e);
      }
    }
  }

  /** One link of a walk: from {@code from} (ANY: every individual) along {@code link}, forward or backward. */
  private Set<Node> step(Node link, Set<Node> from, boolean forward) {
    if (link.equals(Vocabulary.TOP_OBJECT_PROPERTY)) {
      return ANY;
    }
    if (from == ANY) {
      return forward ? facts.allObjects(link) : facts.allSubjects(link);
    }
    Set<Node> to = new HashSet<>();
    for (Node n : from) {
      to.addAll(forward ? facts.objects(link, n) : facts.subjects(link, n));
    }
    return to;
  }
}
