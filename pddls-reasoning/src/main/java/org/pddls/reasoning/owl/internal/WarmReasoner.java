package org.pddls.reasoning.owl.internal;

import java.time.Duration;
import java.util.Collection;
import java.util.Collections;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.stream.Collectors;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;
import org.apache.jena.sparql.graph.GraphReadOnly;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.SourceSpan;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.internal.Graphs;
import org.pddls.reasoning.kb.internal.OfflineOwlApi;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.owl.InconsistentKnowledgeException;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.semanticweb.HermiT.Configuration;
import org.semanticweb.HermiT.Reasoner;
import org.semanticweb.HermiT.datatypes.MalformedLiteralException;
import org.semanticweb.owlapi.model.IRI;
import org.semanticweb.owlapi.model.OWLAxiom;
import org.semanticweb.owlapi.model.OWLNamedIndividual;
import org.semanticweb.owlapi.model.OWLOntology;
import org.semanticweb.owlapi.model.OWLOntologyManager;
import org.semanticweb.owlapi.model.parameters.Imports;
import org.semanticweb.owlapi.reasoner.InferenceType;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One HermiT reasoner over one knowledge base's ontology, classified and realized once. Extra facts are
 * added to that ontology and HermiT is flushed; only the difference to the previous call's facts is
 * applied, so a control loop whose scene changes a little sends HermiT a little. The base axioms are never
 * removed.
 */
public final class WarmReasoner implements OwlInferences {

  private static final Logger LOG = LoggerFactory.getLogger(WarmReasoner.class);

  private final KnowledgeBase kb;
  private final ReasonerSettings settings;
  private final OWLOntologyManager manager;
  private final OWLOntology ontology;
  private final Set<OWLAxiom> baseAxioms;
  private final InertFacts inert;
  private final AboxAxioms abox;
  private final Reasoner reasoner;
  private final Map<String, Duration> timings;
  private Set<OWLAxiom> currentExtra = Set.of();
  /** What the last materialization pushed to HermiT, and what it inferred from it (see withoutOwnInferences). */
  private Graph lastPremises;
  private Graph lastInferred;
  private final RecentMaterializations recent = new RecentMaterializations();
  private Graph baseInferred;

  private WarmReasoner(KnowledgeBase kb, ReasonerSettings settings, OWLOntologyManager manager,
      OWLOntology ontology, Reasoner reasoner, Map<String, Duration> timings) {
    this.kb = kb;
    this.settings = settings;
    this.manager = manager;
    this.ontology = ontology;
    this.baseAxioms = ontology.axioms().collect(Collectors.toUnmodifiableSet());
    this.inert = new InertFacts(
        baseAxioms.stream().filter(OWLAxiom::isLogicalAxiom).flatMap(OWLAxiom::signature)
            .map(e -> e.getIRI().toString()).collect(Collectors.toSet()),
        baseAxioms.stream().flatMap(OWLAxiom::individualsInSignature)
            .map(e -> e.getIRI().toString()).collect(Collectors.toSet()));
    this.abox = new AboxAxioms(ontology, manager.getOWLDataFactory());
    this.reasoner = reasoner;
    this.timings = Collections.unmodifiableMap(timings);
  }

  public static WarmReasoner prepare(KnowledgeBase kb, ReasonerSettings settings, ErrorHandler handler) {
    Map<String, Duration> timings = new LinkedHashMap<>();
    OWLOntologyManager manager = OfflineOwlApi.manager();
    OWLOntology ontology =
        timed(timings, "bridge", () -> Watchdog.run("bridging to OWL", settings, () -> {},
            () -> OntologyBridge.toOntology(manager, kb.graph(), Collections.emptyIterator())));
    if (settings.checkProfile()) {
      timed(timings, "profile", () -> {
        ProfileCheck.warn(ontology, ProfileCheck.label(kb), settings.maxProfileWarnings(), handler);
        return null;
      });
    }
    Configuration c = new Configuration();
    c.individualTaskTimeout = settings.taskTimeout().toMillis();
    c.throwInconsistentOntologyException = false;
    c.ignoreUnsupportedDatatypes = true;
    c.bufferChanges = true;
    Reasoner[] holder = new Reasoner[1];
    Runnable interrupt = () -> {
      if (holder[0] != null) {
        holder[0].interrupt();
      }
    };
    Reasoner reasoner;
    try {
      reasoner = timed(timings, "load", () -> Watchdog.run("loading", settings, interrupt,
          () -> new Reasoner(c, ontology)));
    } catch (MalformedLiteralException e) {
      throw illTyped(e, ProfileCheck.label(kb));
    }
    holder[0] = reasoner;
    boolean consistent = timed(timings, "consistency",
        () -> Watchdog.run("consistency check", settings, reasoner::interrupt, reasoner::isConsistent));
    if (!consistent) {
      reasoner.dispose();
      throw Explainer.inconsistent(ontology, kb, null, settings.deadline().bound(settings.explanationTimeout()));
    }
    timed(timings, "classify", () -> Watchdog.run("classification", settings, reasoner::interrupt, () -> {
      reasoner.precomputeInferences(InferenceType.CLASS_HIERARCHY, InferenceType.OBJECT_PROPERTY_HIERARCHY);
      return null;
    }));
    timed(timings, "realize", () -> Watchdog.run("realization", settings, reasoner::interrupt, () -> {
      reasoner.precomputeInferences(InferenceType.CLASS_ASSERTIONS);
      return null;
    }));
    LOG.debug("HermiT prepared {} axioms: {}", ontology.getAxiomCount(), timings);
    return new WarmReasoner(kb, settings, manager, ontology, reasoner, timings);
  }

  @Override
  public synchronized Graph inferred() {
    if (baseInferred == null) {
      baseInferred = new GraphReadOnly(inferFor(null, null, null, null));
    }
    return baseInferred;
  }

  @Override
  public synchronized Graph infer(Graph extraAssertions, Collection<String> individualIris,
      Collection<String> propertyIris) {
    return inferFor(extraAssertions, extraAssertions, individualIris, propertyIris);
  }

  @Override
  public synchronized Graph materialize(Graph data) {
    return materialize(data, null, null);
  }

  @Override
  public synchronized Graph materialize(Graph data, Collection<String> individualIris,
      Collection<String> propertyIris) {
    long start = System.nanoTime();
    Graph pushed = withoutOwnInferences(inert.extraOf(data, kb.graph()));
    Set<OWLAxiom> wanted = pushed.isEmpty() ? Set.of() : extraAxioms(pushed);
    Set<String> individuals = individualIris == null ? null : Set.copyOf(individualIris);
    Set<String> properties = propertyIris == null ? null : Set.copyOf(propertyIris);
    Graph known = recent.find(wanted, individuals, properties, data);
    LOG.debug("materialize: {} triples, {} pushed to HermiT ({}), in {} ms", data.size(), pushed.size(),
        known != null ? "asked before" : "new", (System.nanoTime() - start) / 1_000_000);
    Graph out;
    if (known != null) {
      out = Graphs.newGraph();
      known.find().forEachRemaining(out::add);
    } else {
      // data as what the caller asserts: with the knowledge base's triples, it is the asserted + extra triples.
      out = inferFor(pushed, wanted, data, individualIris, propertyIris);
      recent.remember(wanted, individuals, properties, data, out);
    }
    lastPremises = pushed;
    // A copy: the caller may change the graph it gets.
    lastInferred = Graphs.newGraph();
    out.find().forEachRemaining(lastInferred::add);
    return out;
  }


  /**
   * {@code extra} without what the previous materialization inferred, when that one's premises are all still
   * in {@code extra}: those triples are entailed by the base and the premises, so they add nothing to what
   * HermiT entails (and pushing them anyway made the second OWL step of OWL → CP → OWL send the first step's
   * class hierarchy and types back to HermiT, a reload each time, since the extra axioms then differed
   * between the two steps).
   */
  private Graph withoutOwnInferences(Graph extra) {
    if (lastInferred == null || lastInferred.isEmpty() || lastPremises.size() > extra.size()
        || !lastPremises.find().filterDrop(extra::contains).toList().isEmpty()) {
      return extra;
    }
    Graph kept = Graphs.newGraph();
    extra.find().filterDrop(lastInferred::contains).forEachRemaining(kept::add);
    return kept;
  }

  @Override
  public boolean inert(Graph data, Collection<Triple> facts) {
    return inert.allInert(data, facts, kb.graph());
  }

  @Override
  public Map<String, Duration> timings() {
    return timings;
  }

  @Override
  public synchronized Entailment entailment(Graph extraAssertions, Triple fact) {
    OWLAxiom[] question = FactAxioms.of(manager.getOWLDataFactory(), ontology, fact);
    useExtra(extraAssertions);
    if (question == null) {
      return Entailment.NOT_ENTAILED;
    }
    return Watchdog.run("entailment check", settings, reasoner::interrupt, () -> {
      if (reasoner.isEntailed(question[0])) {
        return Entailment.ENTAILED;
      }
      return reasoner.isEntailed(question[1]) ? Entailment.CONTRADICTED : Entailment.NOT_ENTAILED;
    });
  }

  /**
   * Null individuals: every named individual of the ontology with the extra facts; null properties: every
   * object property. {@code extra} goes to HermiT; {@code known} (a superset) is what the caller asserts, left
   * out of the result.
   */
  private Graph inferFor(Graph extra, Graph known, Collection<String> individualIris,
      Collection<String> propertyIris) {
    return inferFor(extra, extra == null || extra.isEmpty() ? Set.of() : extraAxioms(extra), known, individualIris,
        propertyIris);
  }

  /** {@code wanted}: the axioms of {@code extra} that the base lacks. */
  private Graph inferFor(Graph extra, Set<OWLAxiom> wanted, Graph known, Collection<String> individualIris,
      Collection<String> propertyIris) {
    long start = System.nanoTime();
    useExtra(extra, wanted);
    long used = System.nanoTime();
    Set<OWLNamedIndividual> individuals = individuals(individualIris);
    Set<String> properties = propertyIris == null ? null : Set.copyOf(propertyIris);
    long all = individualIris == null ? individuals.size() : ontology.individualsInSignature(Imports.INCLUDED).count();
    Materializer m = new Materializer(reasoner, ontology, settings, kb.graph(), known);
    Graph out = Watchdog.run("materialization", settings, reasoner::interrupt,
        () -> m.run(individuals, properties, all));
    LOG.debug("HermiT: bridge + update + consistency {} ms, materialization {} ms ({} individuals)",
        (used - start) / 1_000_000, (System.nanoTime() - used) / 1_000_000, individuals.size());
    return out;
  }

  /** Makes the ontology the base plus {@code extra}, and checks that it is still consistent. */
  private void useExtra(Graph extra) {
    useExtra(extra, extra == null || extra.isEmpty() ? Set.of() : extraAxioms(extra));
  }

  private void useExtra(Graph extra, Set<OWLAxiom> wanted) {
    applyExtra(wanted);
    boolean consistent = Watchdog.run("consistency check", settings, reasoner::interrupt, reasoner::isConsistent);
    if (!consistent) {
      throw Explainer.inconsistent(ontology, kb, extra, settings.deadline().bound(settings.explanationTimeout()));
    }
  }

  /** The axioms of {@code extra} that the base lacks: built directly for plain ABox triples, else parsed. */
  private Set<OWLAxiom> extraAxioms(Graph extra) {
    Set<OWLAxiom> direct = abox.of(extra);
    Set<OWLAxiom> all = direct != null ? direct : OntologyBridge.axiomsOf(manager, ontology, extra);
    return all.stream().filter(a -> !baseAxioms.contains(a)).collect(Collectors.toSet());
  }

  private void applyExtra(Set<OWLAxiom> wanted) {
    if (wanted.equals(currentExtra)) {
      return;
    }
    Set<OWLAxiom> remove = new HashSet<>(currentExtra);
    remove.removeAll(wanted);
    Set<OWLAxiom> add = new HashSet<>(wanted);
    add.removeAll(currentExtra);
    manager.removeAxioms(ontology, remove.stream());
    manager.addAxioms(ontology, add.stream());
    currentExtra = Set.copyOf(wanted);
    long start = System.nanoTime();
    boolean incremental = reasoner.canProcessPendingChangesIncrementally();
    Watchdog.run("update", settings, reasoner::interrupt, () -> {
      reasoner.flush();
      reasoner.precomputeInferences(InferenceType.CLASS_HIERARCHY, InferenceType.CLASS_ASSERTIONS);
      return null;
    });
    if (LOG.isDebugEnabled()) {
      LOG.debug("HermiT update (+{} -{} axioms, incremental={}) in {} ms; added e.g. {}", add.size(), remove.size(),
          incremental, (System.nanoTime() - start) / 1_000_000, add.stream().limit(3).toList());
    }
  }

  private Set<OWLNamedIndividual> individuals(Collection<String> iris) {
    if (iris == null) {
      return ontology.individualsInSignature(Imports.INCLUDED).collect(Collectors.toCollection(LinkedHashSet::new));
    }
    var df = manager.getOWLDataFactory();
    return iris.stream().map(i -> df.getOWLNamedIndividual(IRI.create(i)))
        .collect(Collectors.toCollection(LinkedHashSet::new));
  }

  /**
   * HermiT refuses a literal outside its datatype's lexical space (e.g. {@code "abc"^^xsd:integer}) while
   * loading (its exception passes through {@link Watchdog} as it is): in OWL such a literal denotes nothing,
   * so the knowledge has no model. Bad input, not a failure of ours; the reader's warning before it names
   * the file, line and column.
   */
  private static InconsistentKnowledgeException illTyped(MalformedLiteralException e, String where) {
    String message = e.getMessage();
    return new InconsistentKnowledgeException(List.of(Diagnostic.error(new SourceSpan(where, 0, 0, 0, 0),
        "ill-typed-literal",
        "the knowledge has no model: " + message + " (a literal outside its datatype's lexical space is a"
            + " contradiction in OWL)",
        "fix the literal's lexical form or its datatype (the warning above says where it is)")), List.of());
  }

  private static <T> T timed(Map<String, Duration> timings, String step, Callable<T> work) {
    long start = System.nanoTime();
    try {
      return work.call();
    } catch (RuntimeException e) {
      throw e;
    } catch (Exception e) {
      throw new IllegalStateException(e);
    } finally {
      timings.put(step, Duration.ofNanos(System.nanoTime() - start));
    }
  }

}
