package org.pddls.resolver.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphMemFactory;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.OWL;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Type;
import org.pddls.core.model.TypeHierarchy;
import org.pddls.core.model.TypedName;
import org.pddls.core.write.PddlWriter;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.NameKey;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.PddlTriples;
import org.pddls.reasoning.ReasoningRequest;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.owl.InconsistentKnowledgeException;
import org.pddls.reasoning.owl.OwlInferences;
import org.pddls.reasoning.pipeline.Provenance;
import org.pddls.resolver.AddedFact;
import org.pddls.resolver.CallContext;
import org.pddls.resolver.FilledType;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.ResolverException;
import org.pddls.resolver.ResolverSettings;
import org.pddls.resolver.Unification;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One resolution: names → merged, unified domain → the problem's facts asserted → OWL → CP → OWL → facts
 * added, types filled, objects unified → plain PDDL. Holds the state of one call only.
 */
public final class ResolutionRun {

  private static final Logger LOG = LoggerFactory.getLogger(ResolutionRun.class);

  /** What a {@code Resolver} prepares once and keeps between calls: the reasoner, the TBox equivalences, the settings. */
  public record PreparedKnowledge(KnowledgeReasoner reasoner, Equivalences tbox, ResolverSettings settings,
      ContextResolver contexts) {
    KnowledgeBase kb() {
      return reasoner.knowledge();
    }

    OwlInferences owl() {
      return reasoner.inferences();
    }
  }

  private final PreparedKnowledge warm;
  private final CallContext call;
  private final DiagnosticCollector diags;
  private final long deadline;

  public ResolutionRun(PreparedKnowledge warm, ErrorHandler handler) {
    this(warm, CallContext.NONE, handler);
  }

  public ResolutionRun(PreparedKnowledge warm, CallContext call, ErrorHandler handler) {
    this.warm = warm;
    this.call = call;
    this.diags = new DiagnosticCollector(handler, 100, ResolverException::new);
    this.deadline = call.timeout().map(t -> System.nanoTime() + t.toNanos()).orElse(Long.MAX_VALUE);
  }

  /** Stops the call when its budget is spent or the caller cancelled it, before {@code stage}. */
  private void checkpoint(Problem problem, String stage) {
    if (call.cancelled().getAsBoolean()) {
      throw new ResolverException(Diagnostic.error(problem.span(), "resolve-cancelled",
          "the resolution was cancelled before " + stage, "resolve again when the caller needs it"));
    }
    if (deadline != Long.MAX_VALUE && System.nanoTime() - deadline > 0) {
      throw new ResolverException(Diagnostic.error(problem.span(), "resolve-timeout",
          "the resolution did not finish within " + call.timeout().orElseThrow().toMillis() + " ms (before "
              + stage + ")", "give the call a larger timeout"));
    }
  }

  public Resolution run(List<Domain> domains, Problem problem) {
    long start = System.nanoTime();
    checkpoint(problem, "names and merge");
    if (domains.isEmpty()) {
      diags.report(Diagnostic.error(problem.span(), "resolve-no-domain", "no domain given", "give the problem's domain"));
      diags.throwIfErrors();
    }
    List<Domain> ordered = primaryFirst(domains, problem);
    diags.throwIfErrors();
    LinkedNames problemNames = warm.contexts().resolve(problem, ordered.get(0), diags);
    List<LinkedNames> domainNames = new ArrayList<>();
    for (int i = 0; i < ordered.size(); i++) {
      domainNames.add(i == 0 ? problemNames : warm.contexts().resolve(ordered.get(i), diags));
    }
    DomainMerger.Merged merged = new DomainMerger(warm.tbox().copy(), diags).merge(ordered, domainNames);
    diags.throwIfErrors();
    Domain domain = merged.domain();
    Renaming primary = merged.renamings().get(0);

    // The problem in the merged vocabulary; its objects keep their names (unified after reasoning).
    Map<NameKey, String> bindings = new LinkedHashMap<>(merged.bindings());
    List<TypedName> objects = new ArrayList<>();
    for (TypedName o : problem.objects()) {
      objects.add(primary.object(o));
      PddlTriples.objectIri(problemNames, o.name()).ifPresent(i -> bindings.put(new NameKey(SymbolKind.OBJECT, o.name()), i));
    }
    List<String> imported = warm.settings().importObjects()
        ? importObjects(domain, objects, bindings) : List.of();
    List<InitElement> init = problem.init().stream().map(primary::init).toList();
    Problem renamed = problem.toBuilder().context(null).objects(objects).init(init)
        .goal(primary.formula(problem.goal())).constraints(primary.formula(problem.constraints()))
        .metric(primary.metric(problem.metric())).build();
    LinkedNames names = LinkedNames.of(bindings);

    String source = problem.span().file() == null ? "problem " + problem.name() : problem.span().file();
    checkpoint(problem, "reasoning");
    long reasoning = System.nanoTime();
    ReasoningResult result = reason(domain, renamed, names, source);
    long reasoned = System.nanoTime();
    checkpoint(problem, "facts and types");

    ObjectTable table = ObjectTable.of(domain, renamed, names);
    List<Unification> unifications = new ArrayList<>(merged.unifications());
    Renaming objectRenaming = table.unify(result.graph(), unifications);
    List<FilledType> filled = new ArrayList<>();
    List<TypedName> typed = fillTypes(domain, renamed.objects(), names, result, filled, objectRenaming);
    diags.throwIfErrors();

    List<InitElement> ownInit = renamed.init().stream().map(objectRenaming::init).toList();
    List<AddedFact> added = new AddedFacts(table, objectRenaming).collect(domain, ownInit, result, warm.kb());
    List<InitElement> allInit = new ArrayList<>(ownInit);
    added.forEach(f -> allInit.add(f.atom()));
    Problem out = renamed.toBuilder()
        .requirements(withoutSemantics(renamed.requirements()))
        .objects(typed)
        .init(allInit)
        .goal(objectRenaming.formula(renamed.goal()))
        .constraints(objectRenaming.formula(renamed.constraints()))
        .metric(objectRenaming.metric(renamed.metric()))
        .build();
    Domain outDomain = Requirements.adjust(domain);
    LOG.debug("resolution: names and merge {} ms, pipeline {} ms, facts/types/renaming {} ms",
        (reasoning - start) / 1_000_000, (reasoned - reasoning) / 1_000_000, (System.nanoTime() - reasoned) / 1_000_000);
    return new Resolution(outDomain, out, added, filled, unifications, imported,
        LinkedNames.of(outputBindings(bindings, objectRenaming)));
  }

  /**
   * The IRIs of the output's names: objects and constants under their unified names, a unified name keeping
   * its own IRI (the names it absorbed may have other IRIs, proven the same).
   */
  private static Map<NameKey, String> outputBindings(Map<NameKey, String> bindings, Renaming objectRenaming) {
    Map<NameKey, String> out = new LinkedHashMap<>();
    for (boolean own : new boolean[] {true, false}) {
      bindings.forEach((k, iri) -> {
        boolean object = k.kind() == SymbolKind.OBJECT || k.kind() == SymbolKind.CONSTANT;
        String name = object ? objectRenaming.name(k.kind(), k.name()) : k.name();
        if (PddlNames.same(name, k.name()) == own) {
          out.putIfAbsent(new NameKey(k.kind(), name), iri);
        }
      });
    }
    return out;
  }

  private List<Domain> primaryFirst(List<Domain> domains, Problem problem) {
    List<Domain> ordered = new ArrayList<>();
    problem.domainAmong(domains).ifPresent(ordered::add);
    if (ordered.isEmpty()) {
      if (domains.size() == 1) {
        diags.report(Diagnostic.warning(problem.span(), "resolve-domain-name",
            "the problem names domain " + problem.domain() + ", the domain is " + domains.get(0).name(),
            "correct (:domain ...)"));
        return List.copyOf(domains);
      }
      diags.report(Diagnostic.error(problem.span(), "resolve-unknown-domain",
          "the problem's domain " + problem.domain() + " is none of the domains given "
              + domains.stream().map(Domain::name).toList(), "give the domain the problem names"));
      return ordered;
    }
    domains.stream().filter(d -> d != ordered.get(0)).forEach(ordered::add);
    return ordered;
  }

  // --- reasoning ------------------------------------------------------------------------------------

  private ReasoningResult reason(Domain domain, Problem problem, LinkedNames names, String source) {
    // With rules, the first OWL step materializes everything (a rule may need any inferred fact); the steps
    // after the rules, and all of them without rules, only what the output can hold: the problem's
    // individuals and the bound binary predicates.
    try {
      ReasoningRequest.Builder request =
          ReasoningRequest.builder().problem(domain, problem, names, source).focusOnProblem();
      for (CallContext.Scene scene : call.scene()) {
        request.assertGraph(scene.name(), scene.triples());  // this call's scene knowledge only
      }
      return warm.reasoner().reason(request.build(), diags);
    } catch (InconsistentKnowledgeException e) {
      explainContradiction(domain, problem, names, e);
      throw e;
    }
  }

  /**
   * The problem's facts made the knowledge inconsistent: finds which init facts and object types the
   * knowledge (with the objects' other types) contradicts, and reports each at its position. Only on this
   * path are facts asked one by one.
   */
  private void explainContradiction(Domain domain, Problem problem, LinkedNames names, InconsistentKnowledgeException e) {
    Graph none = GraphMemFactory.createGraphMem2Basic();
    int found = 0;
    for (InitElement el : problem.init()) {
      if (el instanceof Atom a) {
        Optional<Triple> t = PddlTriples.tripleOf(a, names);
        if (t.isPresent() && ask(none, t.get()) == Entailment.CONTRADICTED) {
          diags.report(Diagnostic.error(a.span(), "resolve-contradicted-init",
              "the knowledge entails the negation of init fact " + text(a),
              "remove the fact from :init, or correct the knowledge"));
          found++;
        }
      }
    }
    for (TypedName o : problem.objects()) {
      Optional<String> iri = PddlTriples.objectIri(names, o.name());
      if (iri.isEmpty() || !o.hasType()) {
        continue;
      }
      for (String type : o.type().names()) {
        Optional<String> c = names.iriOf(SymbolKind.TYPE, type);
        if (c.isPresent() && ask(none, Triple.create(uri(iri.get()), RDF.type.asNode(), uri(c.get())))
            == Entailment.CONTRADICTED) {
          diags.report(Diagnostic.error(o.span(), "resolve-contradicted-type",
              "the knowledge says " + o.name() + " is not a " + type + " <" + c.get() + ">",
              "correct the object's type, or leave it untyped to have it filled"));
          found++;
        }
      }
    }
    if (found > 0) {
      throw new ResolverException(diags.diagnostics());
    }
  }

  private Entailment ask(Graph extra, Triple t) {
    try {
      return warm.owl().entailment(extra, t);
    } catch (IllegalArgumentException notIri) {
      return Entailment.NOT_ENTAILED;
    }
  }

  // --- objects --------------------------------------------------------------------------------------

  private List<String> importObjects(Domain domain, List<TypedName> objects, Map<NameKey, String> bindings) {
    Map<String, String> boundTypes = boundTypes(domain, bindings);
    Set<String> known = new HashSet<>(bindings.values());
    Set<String> taken = new HashSet<>();
    objects.forEach(o -> taken.add(PddlNames.key(o.name())));
    domain.constants().forEach(o -> taken.add(PddlNames.key(o.name())));
    Graph kb = warm.kb().graph();
    Set<String> candidates = new LinkedHashSet<>();
    kb.find(Node.ANY, RDF.type.asNode(), OWL.NamedIndividual.asNode()).forEachRemaining(t -> {
      if (t.getSubject().isURI() && !known.contains(t.getSubject().getURI())) {
        candidates.add(t.getSubject().getURI());
      }
    });
    for (String c : boundTypes.keySet()) {
      kb.find(Node.ANY, RDF.type.asNode(), uri(c)).forEachRemaining(t -> {
        if (t.getSubject().isURI() && !known.contains(t.getSubject().getURI())) {
          candidates.add(t.getSubject().getURI());
        }
      });
    }
    if (candidates.isEmpty()) {
      return List.of();
    }
    Graph types = warm.owl().infer(GraphMemFactory.createGraphMem2Basic(), candidates, List.of());
    List<String> imported = new ArrayList<>();
    for (String iri : candidates.stream().sorted().toList()) {
      List<String> fitting = new ArrayList<>();
      boundTypes.forEach((c, name) -> {
        Triple t = Triple.create(uri(iri), RDF.type.asNode(), uri(c));
        if (kb.contains(t) || types.contains(t)) {
          fitting.add(name);
        }
      });
      if (fitting.isEmpty()) {
        continue;
      }
      String name = freshName(iri, taken);
      objects.add(TypedName.of(name, mostSpecific(fitting, domain, types, bindings)));
      bindings.put(new NameKey(SymbolKind.OBJECT, name), iri);
      imported.add(name);
    }
    return imported;
  }

  private static String freshName(String iri, Set<String> taken) {
    String local = iri.replaceAll("^.*[/#:]", "").replaceAll("[^A-Za-z0-9_-]", "_");
    if (local.isEmpty() || !Character.isLetter(local.charAt(0))) {
      local = "o_" + local;
    }
    String name = local;
    for (int i = 2; !taken.add(PddlNames.key(name)); i++) {
      name = local + "_" + i;
    }
    return name;
  }

  /** Bound type IRI → output type name, in the domain's order. */
  private static Map<String, String> boundTypes(Domain domain, Map<NameKey, String> bindings) {
    Map<String, String> out = new LinkedHashMap<>();
    for (TypedName t : domain.types()) {
      String iri = bindings.get(new NameKey(SymbolKind.TYPE, t.name()));
      if (iri != null) {
        out.putIfAbsent(iri, t.name());
      }
    }
    return out;
  }

  private List<TypedName> fillTypes(Domain domain, List<TypedName> objects, LinkedNames names, ReasoningResult result,
      List<FilledType> filled, Renaming objectRenaming) {
    Map<String, String> boundTypes = boundTypes(domain, names.bindings());
    Map<String, TypedName> out = new LinkedHashMap<>();
    for (TypedName o : objects) {
      TypedName r = objectRenaming.object(o);
      boolean untyped = !o.hasType() || o.type().names().stream().allMatch(n -> PddlNames.same(n, TypeHierarchy.OBJECT));
      Optional<String> iri = PddlTriples.objectIri(names, o.name());
      if (untyped && iri.isPresent() && !boundTypes.isEmpty()) {
        List<String> fitting = new ArrayList<>();
        Map<String, Triple> why = new HashMap<>();
        boundTypes.forEach((c, name) -> {
          Triple t = Triple.create(uri(iri.get()), RDF.type.asNode(), uri(c));
          if (result.graph().contains(t)) {
            fitting.add(name);
            why.put(name, t);
          }
        });
        if (!fitting.isEmpty()) {
          String type = mostSpecific(fitting, domain, result.graph(), names.bindings());
          Triple t = why.get(type);
          filled.add(new FilledType(r.name(), iri.get(), type, t.getObject().getURI(),
              result.provenanceOf(t).orElse(new Provenance.Asserted(List.of()))));
          r = new TypedName(r.name(), Type.of(type), r.span());
        }
      }
      out.putIfAbsent(PddlNames.key(r.name()), r);
    }
    return List.copyOf(out.values());
  }

  /**
   * Among bound type names that an object has, the most specific: one no other fitting type is a subtype of
   * (in the domain's hierarchy or the knowledge's rdfs:subClassOf); ties go to the first in domain order.
   */
  private static String mostSpecific(List<String> fitting, Domain domain, Graph graph, Map<NameKey, String> bindings) {
    return TypeHierarchy.of(domain).mostSpecific(fitting, (sub, sup) -> {
      String a = bindings.get(new NameKey(SymbolKind.TYPE, sub));
      String b = bindings.get(new NameKey(SymbolKind.TYPE, sup));
      return a != null && b != null && graph.contains(uri(a), RDFS.subClassOf.asNode(), uri(b));
    });
  }

  // --- facts ----------------------------------------------------------------------------------------

  private static String text(Atom a) {
    return PddlWriter.formula(a);
  }

  private static List<String> withoutSemantics(List<String> requirements) {
    return requirements.stream().filter(r -> !r.equalsIgnoreCase(":semantics")).toList();
  }

  static Node uri(String iri) {
    return NodeFactory.createURI(iri);
  }

}
