package org.pddls.jena.plan;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonObjectBuilder;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.util.Optional;
import org.pddls.core.plan.PlanStep;
import org.pddls.jena.json.PddlJson;
import org.pddls.jena.json.internal.Jsons;
import org.pddls.jena.rdf.PddlVocabulary;

/**
 * A {@link LinkedPlan} as JSON, and as JSON-LD: the same document plus an {@code @context} that maps its
 * keys onto the {@code uri:pddls#} vocabulary (declared in {@code ontologies/pddls.ttl}), so that an RDF
 * consumer reads {@code [] pddls:step ( [ pddls:action <skill-iri> ; pddls:argument ( [ pddls:objectIri
 * <object-iri> ] ) ] )}. Steps and arguments are ordered lists; names without an IRI keep their name
 * only.
 */
public final class PlanDocuments {

  private PlanDocuments() {}

  /** Who planned what: the output's domain and problem names and the planner's name. */
  public record Header(String domain, String problem, String planner) {}

  public static void writeJson(LinkedPlan plan, Header header, Writer out) {
    write(document(plan, header, false), out);
  }

  public static void writeJsonLd(LinkedPlan plan, Header header, Writer out) {
    write(document(plan, header, true), out);
  }

  static JsonObject document(LinkedPlan plan, Header header, boolean linked) {
    JsonObjectBuilder doc = Jsons.PROVIDER.createObjectBuilder();
    if (linked) {
      doc.add("@context", context());
    }
    doc.add("@type", "pddls:Plan")
        .add("domain", header.domain())
        .add("problem", header.problem())
        .add("planner", header.planner())
        .add("length", plan.plan().length());
    double cost = plan.plan().cost().orElse(plan.plan().length());
    if (cost == Math.rint(cost) && Math.abs(cost) < 1e15) {
      doc.add("cost", (long) cost);
    } else {
      doc.add("cost", cost);
    }
    JsonArrayBuilder steps = Jsons.PROVIDER.createArrayBuilder();
    int index = 1;
    for (LinkedStep linkedStep : plan.steps()) {
      PlanStep step = linkedStep.step();
      JsonObjectBuilder s = Jsons.PROVIDER.createObjectBuilder()
          .add("@type", "pddls:PlanStep")
          .add("index", index++)
          .add("action", step.action());
      linkedStep.actionIri().ifPresent(iri -> s.add("actionIri", iri));
      JsonArrayBuilder arguments = Jsons.PROVIDER.createArrayBuilder();
      for (int i = 0; i < step.arguments().size(); i++) {
        arguments.add(argument(step.arguments().get(i), linkedStep.argumentIris().get(i)));
      }
      s.add("arguments", arguments);
      steps.add(s);
    }
    return doc.add("steps", steps).build();
  }

  private static JsonObjectBuilder argument(String name, Optional<String> iri) {
    JsonObjectBuilder a = Jsons.PROVIDER.createObjectBuilder().add("name", name);
    iri.ifPresent(i -> a.add("iri", i));
    return a;
  }

  private static JsonObject context() {
    return Jsons.PROVIDER.createObjectBuilder()
        .add("pddls", PddlVocabulary.PDDLS)
        .add("domain", "pddls:domainName")
        .add("problem", "pddls:problemName")
        .add("planner", "pddls:planner")
        .add("length", "pddls:planLength")
        .add("cost", "pddls:planCost")
        .add("steps", container("pddls:step"))
        .add("index", "pddls:stepIndex")
        .add("action", "pddls:actionName")
        .add("actionIri", Jsons.PROVIDER.createObjectBuilder().add("@id", "pddls:action").add("@type", "@id"))
        .add("arguments", container("pddls:argument"))
        .add("name", "pddls:objectName")
        .add("iri", Jsons.PROVIDER.createObjectBuilder().add("@id", "pddls:objectIri").add("@type", "@id"))
        .build();
  }

  private static JsonObjectBuilder container(String id) {
    return Jsons.PROVIDER.createObjectBuilder().add("@id", id).add("@container", "@list");
  }

  private static void write(JsonObject document, Writer out) {
    try {
      out.write(PddlJson.toText(document, true));
      out.flush();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
