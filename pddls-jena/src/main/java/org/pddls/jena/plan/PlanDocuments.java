package org.pddls.jena.plan;

import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonObjectBuilder;
import jakarta.json.JsonValue;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.util.Optional;
import org.pddls.core.plan.PlanStep;
import org.pddls.jena.json.Jsons;
import org.pddls.jena.json.PddlJson;
import org.pddls.jena.rdf.JsonLdContextForm;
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
    write(document(plan, header, null), out);
  }

  /** The plan as JSON-LD with its context embedded, which every JSON-LD processor reads alike. */
  public static void writeJsonLd(LinkedPlan plan, Header header, Writer out) {
    writeJsonLd(plan, header, JsonLdContextForm.EMBEDDED, out);
  }

  /**
   * The plan as JSON-LD; {@link JsonLdContextForm#REFERENCE} names the context by its IRI
   * ({@link PddlVocabulary#PLAN_CONTEXT_IRI}) instead of embedding it.
   */
  public static void writeJsonLd(LinkedPlan plan, Header header, JsonLdContextForm form, Writer out) {
    JsonValue context = form == JsonLdContextForm.REFERENCE
        ? Jsons.PROVIDER.createValue(PddlVocabulary.PLAN_CONTEXT_IRI)
        : CONTEXT;
    write(document(plan, header, context), out);
  }

  static JsonObject document(LinkedPlan plan, Header header, JsonValue context) {
    JsonObjectBuilder doc = Jsons.PROVIDER.createObjectBuilder();
    if (context != null) {
      doc.add("@context", context);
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

  /** The plan context, {@code ontologies/plan-context.jsonld}: one copy, served and embedded alike. */
  private static final JsonObject CONTEXT = readContext();

  private static JsonObject readContext() {
    try (InputStream in = PlanDocuments.class.getResourceAsStream(PddlVocabulary.PLAN_CONTEXT_RESOURCE)) {
      if (in == null) {
        throw new IllegalStateException("missing class path resource " + PddlVocabulary.PLAN_CONTEXT_RESOURCE);
      }
      return Jsons.PROVIDER.createReader(in).readObject().getJsonObject("@context");
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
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
