package org.pddls.jena.context.internal;

import com.apicatalog.jsonld.JsonLdError;
import com.apicatalog.jsonld.JsonLdOptions;
import com.apicatalog.jsonld.document.JsonDocument;
import com.apicatalog.jsonld.processor.ExpansionProcessor;
import static org.pddls.jena.context.internal.JsonValues.JSON;
import jakarta.json.JsonArray;
import jakarta.json.JsonArrayBuilder;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.jena.context.SymbolKind.Rule;

/**
 * Asks the JSON-LD processor, in one expansion, for the IRI of every name: each name is a {@code @type}
 * value of a probe node, one node per expansion rule. {@code @type} values are IRI-expanded with vocab =
 * true and document-relative = true; the vocabulary node sets {@code @base: null} (so nothing falls back to
 * the base), the term node also {@code @vocab: null}. Nothing here expands an IRI by itself.
 */
final class NameProbe {

  /** What the processor said: per rule, name to expanded value; or the error that stopped it. */
  record Outcome(Map<Rule, Map<String, String>> expanded, JsonLdError error, RuntimeException crash) {}

  private static final Map<Rule, String> NODE = Map.of(
      Rule.INSTANCE, "_:pddls-instance", Rule.VOCABULARY, "_:pddls-vocabulary", Rule.TERM, "_:pddls-term");

  private NameProbe() {}

  static Outcome run(JsonValue context, Map<Rule, List<String>> probes, JsonLdOptions options) {
    JsonArrayBuilder graph = JSON.createArrayBuilder();
    for (Rule rule : Rule.values()) {
      List<String> names = probes.getOrDefault(rule, List.of());
      if (names.isEmpty()) {
        continue;
      }
      var node = JSON.createObjectBuilder();
      if (rule == Rule.VOCABULARY) {
        node.add("@context", JSON.createObjectBuilder().addNull("@base"));
      } else if (rule == Rule.TERM) {
        node.add(
            "@context",
            JSON.createArrayBuilder()
                .add(JSON.createObjectBuilder().addNull("@base"))
                .add(JSON.createObjectBuilder().addNull("@vocab")));
      }
      node.add("@id", NODE.get(rule));
      JsonArrayBuilder types = JSON.createArrayBuilder();
      names.forEach(types::add);
      node.add("@type", types);
      graph.add(node);
    }
    JsonObject doc = JSON.createObjectBuilder().add("@context", context).add("@graph", graph).build();
    JsonArray result;
    try {
      // What JsonLd.expand(doc).options(options).get() does, minus its throw-away default options: those
      // initialise Titanium's default loader, which builds an https client (about 0.5 s of TLS set-up) that
      // is never used, since options carries our loader.
      result = ExpansionProcessor.expand(JsonDocument.of(doc), options, false);
    } catch (JsonLdError e) {
      return new Outcome(Map.of(), e, null);
    } catch (RuntimeException e) {
      return new Outcome(Map.of(), null, e);
    }
    return new Outcome(read(result, probes), null, null);
  }

  private static Map<Rule, Map<String, String>> read(JsonArray result, Map<Rule, List<String>> probes) {
    Map<String, JsonArray> byNode = new HashMap<>();
    for (JsonValue v : result) {
      if (v instanceof JsonObject node
          && node.get("@id") instanceof JsonString id
          && node.get("@type") instanceof JsonArray types) {
        byNode.put(id.getString(), types);
      }
    }
    Map<Rule, Map<String, String>> out = new EnumMap<>(Rule.class);
    for (Rule rule : Rule.values()) {
      List<String> names = probes.getOrDefault(rule, List.of());
      JsonArray types = byNode.get(NODE.get(rule));
      Map<String, String> expanded = new HashMap<>(names.size() * 2);
      if (types != null && types.size() == names.size()) {
        for (int i = 0; i < names.size(); i++) {
          if (types.get(i) instanceof JsonString s) {
            expanded.put(names.get(i), s.getString());
          }
        }
      }
      out.put(rule, expanded);
    }
    return out;
  }

  static List<String> distinct(List<String> names) {
    return new ArrayList<>(new java.util.LinkedHashSet<>(names));
  }
}
