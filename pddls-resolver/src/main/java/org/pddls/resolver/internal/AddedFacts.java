package org.pddls.resolver.internal;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.Triple;
import org.apache.jena.util.iterator.ExtendedIterator;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.diag.StageClock;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Term;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.pipeline.Provenance;
import org.pddls.resolver.AddedFact;

/**
 * The facts a resolution adds to {@code :init}: every fact the result holds for a bound predicate among the objects and constants with IRIs, not already in the problem's init (names compared
 * case-insensitively), found by looking the predicate's IRI up in the graph (never by trying pairs), sorted
 * by predicate (case-insensitively) and then by argument names.
 *
 * <p>At the scaled pegs and holes (N = 1000: 177,665 facts) this is per-fact work, so everything that
 * depends on an argument alone is computed once per IRI (its output name, its term, a number for its
 * lower-case name), duplicates are found by those numbers instead of by building text keys, and the sort
 * compares ranks of names: with names of printable characters, comparing the argument names in turn as
 * strings orders as comparing their space-separated text did.
 */
final class AddedFacts {

  /** An IRI as an argument: its output name, its term, the number of its lower-case name. */
  private record Argument(String iri, String name, ObjectName term, int id) {}

  private static final Argument NONE = new Argument("", "", null, -1);

  private final ObjectTable table;
  private final Renaming objectRenaming;
  private final Map<String, Argument> byIri = new HashMap<>();
  private final Map<String, Integer> idOfLowerName = new HashMap<>();

  AddedFacts(ObjectTable table, Renaming objectRenaming) {
    this.table = table;
    this.objectRenaming = objectRenaming;
  }

  List<AddedFact> collect(Domain domain, List<InitElement> init, ReasoningResult result, KnowledgeBase kb) {
    Map<String, Set<Long>> present = new HashMap<>();
    for (InitElement e : init) {
      if (e instanceof Atom a && a.arguments().size() <= 2) {
        long key = 0;
        boolean names = true;
        for (Term t : a.arguments()) {
          if (!(t instanceof ObjectName o)) {
            names = false;
            break;
          }
          key = (key << 32) | (idOf(PddlNames.key(o.name())) + 1L);
        }
        if (names) {
          present.computeIfAbsent(PddlNames.key(a.predicate()), k -> new HashSet<>()).add(mix(key));
        }
      }
    }
    Set<String> changed = Effects.changedPredicates(domain);
    Graph g = result.graph();
    StageClock clock = StageClock.of("collecting the facts to add", SourceSpan.NONE);
    List<Found> found = new ArrayList<>();
    for (PredicateDeclaration p : domain.predicates()) {
      Optional<String> iri = table.predicateIri(p.name());
      if (iri.isEmpty() || p.arity() < 1 || p.arity() > 2) {
        continue;
      }
      String lower = PddlNames.key(p.name());
      boolean dynamic = changed.contains(lower);
      Set<Long> taken = new HashSet<>(present.getOrDefault(lower, Set.of()));
      Node pn = ResolutionRun.uri(iri.get());
      boolean unary = p.arity() == 1;
      ExtendedIterator<Triple> it = unary ? g.find(Node.ANY, RDF.type.asNode(), pn) : g.find(Node.ANY, pn, Node.ANY);
      try {
        while (it.hasNext()) {
          clock.tick();
          Triple t = it.next();
          Argument a = argument(t.getSubject());
          Argument b = unary ? null : argument(t.getObject());
          if (a == NONE || b == NONE) {
            continue;
          }
          long key = unary ? a.id() + 1L : ((a.id() + 1L) << 32) | (b.id() + 1L);
          if (!taken.add(mix(key))) {
            continue;
          }
          Atom atom = new Atom(p.name(), unary ? List.of(a.term()) : List.of(a.term(), b.term()), SourceSpan.NONE);
          Provenance why = result.provenanceOf(t)
              .orElseGet(() -> new Provenance.Asserted(kb.sourcesOf(t).stream().map(s -> s.name()).toList()));
          List<String> iris = unary ? List.of(a.iri()) : List.of(a.iri(), b.iri());
          found.add(new Found(lower, a, b, new AddedFact(atom, iri.get(), iris, why, dynamic)));
        }
      } finally {
        it.close();
      }
    }
    List<AddedFact> out = new ArrayList<>(sorted(found));
    out.addAll(otherArities(domain, ownInit(init), changed, result));
    return out;
  }

  /**
   * 0-ary and n-ary (n &gt; 2) bound predicates have no RDF reading (a triple says one or two things), so
   * only conditional predicates give them facts: an ASK rule establishes a 0-ary one, a SELECT of n
   * variables an n-ary one (in argument order). They follow the unary and binary facts, sorted by their
   * text. The round in their provenance is the first CP round, which is the only one whose rules can read
   * no such fact (they are not in the graph either).
   */
  private List<AddedFact> otherArities(Domain domain, Set<String> present, Set<String> changed, ReasoningResult result) {
    Map<String, PredicateDeclaration> byIri = new HashMap<>();
    for (PredicateDeclaration p : domain.predicates()) {
      if (p.arity() == 0 || p.arity() > 2) {
        table.predicateIri(p.name()).ifPresent(iri -> byIri.putIfAbsent(iri, p));
      }
    }
    if (byIri.isEmpty()) {
      return List.of();
    }
    java.util.TreeMap<String, AddedFact> out = new java.util.TreeMap<>();
    for (EstablishedFact fact : result.facts()) {
      PredicateDeclaration p = byIri.get(fact.predicate());
      if (p == null || p.arity() != fact.arguments().size()) {
        continue;
      }
      List<Term> terms = new ArrayList<>();
      List<String> iris = new ArrayList<>();
      for (Node n : fact.arguments()) {
        Argument a = argument(n);
        if (a == NONE) {
          break;
        }
        terms.add(a.term());
        iris.add(a.iri());
      }
      if (terms.size() != p.arity()) {
        continue;
      }
      Atom atom = new Atom(p.name(), terms, SourceSpan.NONE);
      String key = textKey(atom);
      if (present.contains(key) || out.containsKey(key)) {
        continue;
      }
      out.put(key, new AddedFact(atom, fact.predicate(), iris,
          new Provenance.Established(fact.predicate(), fact.rule().id(), 1),
          changed.contains(PddlNames.key(p.name()))));
    }
    return List.copyOf(out.values());
  }

  /** The problem's own 0-ary and n-ary facts, as lower-case text, so that none is added twice. */
  private static Set<String> ownInit(List<InitElement> init) {
    Set<String> own = new HashSet<>();
    for (InitElement e : init) {
      if (e instanceof Atom a && (a.arguments().isEmpty() || a.arguments().size() > 2)) {
        own.add(textKey(a));
      }
    }
    return own;
  }

  private static String textKey(Atom atom) {
    StringBuilder key = new StringBuilder(atom.predicate());
    for (Term t : atom.arguments()) {
      key.append(' ').append(t instanceof ObjectName o ? o.name() : t.toString());
    }
    return PddlNames.key(key.toString());
  }

  private record Found(String predicate, Argument a, Argument b, AddedFact fact) {}

  private List<AddedFact> sorted(List<Found> found) {
    // Ranks of the predicates and of the argument names in String order: the sort then compares numbers.
    Map<String, Integer> rank = ranks(byIri.values().stream().filter(a -> a != NONE).map(Argument::name).toList());
    Map<String, Integer> predicateRank = ranks(found.stream().map(Found::predicate).toList());
    record Keyed(int predicate, int a, int b, AddedFact fact) {}
    Keyed[] keyed = new Keyed[found.size()];
    for (int i = 0; i < keyed.length; i++) {
      Found f = found.get(i);
      keyed[i] = new Keyed(predicateRank.get(f.predicate()), rank.get(f.a().name()),
          f.b() == null ? -1 : rank.get(f.b().name()), f.fact());
    }
    Arrays.sort(keyed, (x, y) -> x.predicate() != y.predicate() ? Integer.compare(x.predicate(), y.predicate())
        : x.a() != y.a() ? Integer.compare(x.a(), y.a()) : Integer.compare(x.b(), y.b()));
    List<AddedFact> out = new ArrayList<>(keyed.length);
    for (Keyed k : keyed) {
      out.add(k.fact());
    }
    return out;
  }

  private static Map<String, Integer> ranks(List<String> values) {
    Map<String, Integer> rank = new HashMap<>();
    values.stream().distinct().sorted().forEach(v -> rank.put(v, rank.size()));
    return rank;
  }

  private Argument argument(Node n) {
    if (!n.isURI()) {
      return NONE;
    }
    return byIri.computeIfAbsent(n.getURI(), iri -> {
      String declared = table.nameOf(iri);
      if (declared == null) {
        return NONE;
      }
      String name = objectRenaming.name(SymbolKind.OBJECT, declared);
      return new Argument(iri, name, ObjectName.of(name), idOf(PddlNames.key(name)));
    });
  }

  /**
   * A bijection of longs (SplitMix64's finalizer) that spreads the pair keys: {@code Long.hashCode} of
   * {@code a << 32 | b} is {@code a ^ b}, which puts the pairs of N objects in about N buckets.
   */
  private static long mix(long z) {
    z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
    z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
    return z ^ (z >>> 31);
  }

  private int idOf(String lowerName) {
    return idOfLowerName.computeIfAbsent(lowerName, k -> idOfLowerName.size());
  }
}
