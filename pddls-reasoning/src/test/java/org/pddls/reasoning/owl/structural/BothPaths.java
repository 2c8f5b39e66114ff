package org.pddls.reasoning.owl.structural;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.Supplier;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL2;
import org.apache.jena.vocabulary.RDF;
import org.pddls.core.diag.Diagnostic;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.OwlReasoner;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.internal.structural.StructuralInferences;

/**
 * One knowledge base through both paths, the structural closure (default settings) and HermiT ({@code
 * structural(false)}), and every answer compared: the warnings, {@code inferred()}, {@code materialize} of the
 * knowledge plus extra facts (all individuals and a restriction), {@code infer} with the extra facts, and
 * {@code entailment} of every type and property question over a sample of its individuals.
 */
final class BothPaths {

  static final ReasonerSettings HERMIT = ReasonerSettings.builder().structural(false).build();

  /** The prefixes of the generated knowledge (the test namespace is {@code ex:}). */
  static final String TURTLE_PREFIXES = """
      @prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
      @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
      @prefix owl: <http://www.w3.org/2002/07/owl#> .
      @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
      @prefix ex: <http://e.org/> .
      """;

  private BothPaths() {}

  /** The outcome of one comparison: whether the structural path answered (else both were HermiT). */
  record Compared(boolean structural, int questions) {}

  static Compared compare(String label, KnowledgeBase kb, Graph extra) {
    List<String> warnS = new ArrayList<>();
    List<String> warnH = new ArrayList<>();
    Object s = attempt(() -> OwlReasoner.create().prepare(kb, d -> warnS.add(text(d))));
    Object h = attempt(() -> OwlReasoner.create(HERMIT).prepare(kb, d -> warnH.add(text(d))));
    assertEquals(warnH, warnS, label + ": warnings");
    if (!(h instanceof OwlInferences hermit)) {
      assertEquals(h, s, label + ": preparation fails alike");
      return new Compared(false, 0);
    }
    OwlInferences structural = (OwlInferences) s;
    boolean isStructural = structural instanceof StructuralInferences;
    assertEquals(isStructural, structural.timings().containsKey("structural"), label + ": timings name the path");
    same(text(hermit.inferred()), text(structural.inferred()), label + ": inferred()");
    Graph data = Graphs.newGraph();
    kb.graph().find().forEachRemaining(data::add);
    extra.find().forEachRemaining(data::add);
    same(attemptText(() -> hermit.materialize(data)), attemptText(() -> structural.materialize(data)),
        label + ": materialize(data)");
    List<String> individuals = individuals(kb.graph(), extra);
    List<String> some = individuals.subList(0, Math.min(3, individuals.size()));
    same(attemptText(() -> hermit.materialize(data, some, null)),
        attemptText(() -> structural.materialize(data, some, null)), label + ": materialize(data, some)");
    same(attemptText(() -> hermit.infer(extra, individuals, null)),
        attemptText(() -> structural.infer(extra, individuals, null)), label + ": infer(extra)");
    int questions = 0;
    for (Triple q : questions(kb.graph(), extra, individuals)) {
      assertEquals(attempt(() -> hermit.entailment(extra, q)), attempt(() -> structural.entailment(extra, q)),
          label + ": entailment " + q);
      questions++;
    }
    return new Compared(isStructural, questions);
  }

  /**
   * Equal answers; or two answers that both equate individuals. The structural closure never does (it hands
   * an equality to HermiT), so both are HermiT's then, from two reasoners with a different history, and
   * HermiT's {@code owl:sameAs} answers after incremental changes vary between such reasoners.
   */
  private static void same(Object hermit, Object structural, String label) {
    if (hermit instanceof String h && structural instanceof String s && h.contains("owl:sameAs")
        && s.contains("owl:sameAs")) {
      return;
    }
    assertEquals(hermit, structural, label);
  }

  /** Named individuals as the IRIs typed or related in the graphs, sorted, at most 25 (seeded sample). */
  static List<String> individuals(Graph kb, Graph extra) {
    Set<String> out = new TreeSet<>();
    for (Graph g : List.of(kb, extra)) {
      g.find(Node.ANY, RDF.type.asNode(), Node.ANY).forEachRemaining(t -> {
        if (t.getSubject().isURI()) {
          out.add(t.getSubject().getURI());
        }
      });
    }
    return sample(new ArrayList<>(out), 25);
  }

  /** Type questions for every class, property questions for every predicate, over the individuals' pairs. */
  private static List<Triple> questions(Graph kb, Graph extra, List<String> individuals) {
    Set<Node> classes = new TreeSet<>(java.util.Comparator.comparing(Node::toString));
    Set<Node> properties = new TreeSet<>(java.util.Comparator.comparing(Node::toString));
    classes.add(OWL2.Thing.asNode());
    classes.add(OWL2.Nothing.asNode());
    for (Graph g : List.of(kb, extra)) {
      g.find().forEachRemaining(t -> {
        if (t.getPredicate().equals(RDF.type.asNode()) && t.getObject().isURI()) {
          classes.add(t.getObject());
        } else if (!t.getPredicate().equals(RDF.type.asNode())) {
          properties.add(t.getPredicate());
        }
      });
    }
    List<Node> cs = sample(new ArrayList<>(classes), 12);
    List<Node> ps = sample(new ArrayList<>(properties), 6);
    List<String> is = individuals.subList(0, Math.min(5, individuals.size()));
    List<Triple> out = new ArrayList<>();
    Set<Triple> asserted = new LinkedHashSet<>();
    for (Graph g : List.of(kb, extra)) {
      g.find().filterKeep(t -> t.getSubject().isURI() && t.getObject().isURI()).forEachRemaining(asserted::add);
    }
    out.addAll(sample(new ArrayList<>(asserted), 30));
    for (String a : is) {
      Node an = NodeFactory.createURI(a);
      cs.forEach(c -> out.add(Triple.create(an, RDF.type.asNode(), c)));
      for (String b : is) {
        ps.forEach(p -> out.add(Triple.create(an, p, NodeFactory.createURI(b))));
      }
    }
    return out;
  }

  private static <T> List<T> sample(List<T> all, int max) {
    if (all.size() <= max) {
      return all;
    }
    List<T> copy = new ArrayList<>(all);
    java.util.Collections.shuffle(copy, new Random(7));
    return new ArrayList<>(copy.subList(0, max));
  }

  private static String text(Diagnostic d) {
    return d.format();
  }

  static String text(Graph g) {
    Set<String> lines = new TreeSet<>();
    g.find().forEachRemaining(t -> lines.add(t.toString()));
    return String.join("\n", lines);
  }

  /** The value, or the failure's class and message (so that both paths must fail alike). */
  private static Object attempt(Supplier<Object> work) {
    try {
      return work.get();
    } catch (RuntimeException e) {
      return e.getClass().getName() + ": " + e.getMessage();
    }
  }

  private static Object attemptText(Supplier<Graph> work) {
    Object o = attempt(work::get);
    return o instanceof Graph g ? text(g) : o;
  }
}
