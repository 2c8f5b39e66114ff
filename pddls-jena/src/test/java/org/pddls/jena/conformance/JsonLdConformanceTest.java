package org.pddls.jena.conformance;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFParser;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Action;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Structure;
import org.pddls.core.model.TypedName;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanStep;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.ContextSettings;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.json.Examples;
import org.pddls.jena.plan.LinkedPlan;
import org.pddls.jena.plan.PlanDocuments;
import org.pddls.jena.rdf.PddlRdf;

/**
 * {@code --to jsonld} read by Titanium, pyld, rdflib and jsonld.js gives the graph {@code --to turtle}
 * writes, for every domain and problem of the IPC corpus (system property {@code pddls.corpus}) and of the
 * scenarios; plans as JSON-LD give every processor the graph Titanium gives. Absent processors (or corpus)
 * are skipped with a message; the counts are printed.
 */
class JsonLdConformanceTest {
  private static final PddlRdf RDF = PddlRdf.create();

  @Test
  void documentsGiveTheTurtleGraphInEveryProcessor(@TempDir Path dir) throws IOException {
    List<Path> inputs = new ArrayList<>(Examples.exampleFiles());
    if (Examples.corpusPresent()) {
      inputs.addAll(Examples.corpusFiles());
    } else {
      System.out.println("IPC corpus absent (system property pddls.corpus): scenarios only");
    }
    Assumptions.assumeFalse(inputs.isEmpty(), "no scenarios or corpus found: skipped");
    Map<Path, java.util.function.Supplier<Model>> expected = new LinkedHashMap<>();
    int i = 0;
    for (Path input : inputs) {
      PddlDocument doc = Examples.parse(input);
      Path jsonLd = dir.resolve(String.format("%03d-%s.jsonld", i++, input.getFileName()));
      Files.writeString(jsonLd, RDF.toJsonLdText(doc));
      Path turtle = dir.resolve(jsonLd.getFileName() + ".expected.ttl");
      try (java.io.OutputStream out = Files.newOutputStream(turtle)) {
        RDF.writeRdf(RDF.toRdf(doc), Lang.TURTLE, out);
      }
      expected.put(jsonLd, () -> turtleGraph(turtle));
    }
    GraphConformance.Result result = GraphConformance.checkLazily(expected, dir);
    System.out.println(result.summary(expected.size() + " documents"));
    assertTrue(result.failures().isEmpty(), String.join("\n", result.failures()));
    assertEquals(expected.size(), result.counts().get("titanium")[0]);
  }

  @Test
  void plansGiveEveryProcessorOneGraph(@TempDir Path dir) throws IOException {
    Map<Path, Model> expected = new LinkedHashMap<>();
    int i = 0;
    for (Path[] pair : scenarioPairs()) {
      Domain domain = (Domain) Examples.parse(pair[0]);
      Problem problem = (Problem) Examples.parse(pair[1]);
      LinkedNames names = ContextResolver.create(ContextSettings.builder().build())
          .resolve(problem, domain, ErrorHandler.silent());
      LinkedPlan plan = LinkedPlan.of(somePlan(domain, problem), List.of(names));
      StringWriter w = new StringWriter();
      PlanDocuments.writeJsonLd(plan, new PlanDocuments.Header(domain.name(), problem.name(), "test"), w);
      Path file = dir.resolve("plan-" + i++ + ".jsonld");
      Files.writeString(file, w.toString());
      Model titanium = ModelFactory.createDefaultModel();
      RDFParser.create().source(file).lang(Lang.JSONLD11).parse(titanium);
      assertTrue(titanium.size() > 10, "the plan has a graph");
      expected.put(file, titanium);
    }
    Assumptions.assumeFalse(expected.isEmpty(), "no scenarios found: skipped");
    GraphConformance.Result result = GraphConformance.check(expected, dir);
    System.out.println(result.summary(expected.size() + " plans"));
    assertTrue(result.failures().isEmpty(), String.join("\n", result.failures()));
  }

  /** Steps of every action of the domain over the problem's first objects: a plan's shape, not a valid one. */
  private static Plan somePlan(Domain domain, Problem problem) {
    List<PlanStep> steps = new ArrayList<>();
    List<String> objects = problem.objects().stream().map(TypedName::name).toList();
    for (Structure s : domain.structures()) {
      if (s instanceof Action a) {
        List<String> args = new ArrayList<>();
        for (int k = 0; k < a.parameters().size(); k++) {
          args.add(objects.isEmpty() ? "x" : objects.get(k % objects.size()));
        }
        steps.add(new PlanStep(a.name(), args));
      }
    }
    return Plan.of(steps);
  }

  private static List<Path[]> scenarioPairs() throws IOException {
    List<Path[]> pairs = new ArrayList<>();
    String fixtures = System.getProperty("pddls.fixtures");
    if (fixtures == null) {
      return pairs;
    }
    Path scenarios = Path.of(fixtures).resolve("scenarios");
    for (String name : List.of("stacking", "pegs-and-holes")) {
      Path d = scenarios.resolve(name);
      if (Files.isDirectory(d)) {
        pairs.add(new Path[] {d.resolve("domain.pddls"), d.resolve("problem.pddls")});
      }
    }
    return pairs;
  }

  /** What {@code --to turtle} wrote, read back. */
  private static Model turtleGraph(Path turtle) {
    Model m = ModelFactory.createDefaultModel();
    RDFParser.create().source(turtle).lang(Lang.TURTLE).parse(m);
    return m;
  }
}
