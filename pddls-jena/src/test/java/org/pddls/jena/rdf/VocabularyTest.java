package org.pddls.jena.rdf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import jakarta.json.JsonObject;
import jakarta.json.JsonString;
import jakarta.json.JsonValue;
import java.io.InputStream;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.apache.jena.vocabulary.RDF;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.jena.json.Jsons;
import org.pddls.jena.json.internal.Keys;

/** The vocabulary files agree with each other and with the code, and the JSON-LD reader fetches nothing. */
class VocabularyTest {
  private static JsonObject context() throws Exception {
    try (InputStream in = PddlRdf.class.getResourceAsStream(PddlVocabulary.CONTEXT_RESOURCE)) {
      return Jsons.PROVIDER.createReader(in).readObject().getJsonObject("@context");
    }
  }

  private static Model ontologies() {
    Model m = ModelFactory.createDefaultModel();
    for (String r : List.of(PddlVocabulary.PDDL_ONTOLOGY_RESOURCE, PddlVocabulary.PDDLS_ONTOLOGY_RESOURCE)) {
      RDFDataMgr.read(m, PddlRdf.class.getResourceAsStream(r), Lang.TURTLE);
    }
    return m;
  }

  private static List<String> constants(Class<?> c) throws IllegalAccessException {
    List<String> out = new ArrayList<>();
    for (Field f : c.getFields()) {
      if (Modifier.isStatic(f.getModifiers()) && f.getType() == String.class) {
        String v = (String) f.get(null);
        if (!v.startsWith("@")) {
          out.add(v);
        }
      }
    }
    return out;
  }

  @Test
  void everyKeyAndKindOfTheCodeIsATermOfTheContext() throws Exception {
    JsonObject ctx = context();
    List<String> all = new ArrayList<>(constants(Keys.class));
    all.addAll(constants(Keys.Kind.class));
    for (String key : all) {
      assertTrue(ctx.containsKey(key), key + " is not defined in pddl-context.jsonld");
    }
  }

  @Test
  void everyTermOfTheContextIsDeclaredInTheOntologies() throws Exception {
    Model onto = ontologies();
    for (var e : context().entrySet()) {
      JsonValue v = e.getValue();
      if (v instanceof JsonObject o && o.get("@id") instanceof JsonString id && id.getString().startsWith("uri:")) {
        assertTrue(onto.contains(onto.createResource(id.getString()), RDF.type), id.getString() + " is not in pddl.ttl/pddls.ttl");
      }
    }
  }

  @Test
  void theSeedsIrisAreThere() {
    Model onto = ontologies();
    assertTrue(onto.contains(onto.createResource("uri:pddls#establishedWith"), RDF.type));
    assertTrue(onto.contains(onto.createResource("uri:pddl#Action"), RDF.type));
  }

  /** A context reference to a loopback server: refused, and the server sees no request. */
  @Test
  void remoteContextsAreNeverFetched() throws Exception {
    HttpServer server = HttpServer.create(new InetSocketAddress("127.0.0.1", 0), 0);
    AtomicInteger requests = new AtomicInteger();
    server.createContext("/", x -> {
      requests.incrementAndGet();
      x.sendResponseHeaders(200, -1);
      x.close();
    });
    server.start();
    try {
      String url = "http://127.0.0.1:" + server.getAddress().getPort() + "/context.jsonld";
      String doc = "{\"@context\": [\"" + PddlVocabulary.CONTEXT_IRI + "\", \"" + url + "\"],"
          + " \"@type\": \"pddl:Domain\", \"pddl:domain\": \"d\"}";
      PddlRdfException e = assertThrows(PddlRdfException.class,
          () -> PddlRdf.create().jsonLdToRdf(doc, "remote.jsonld", ErrorHandler.silent()));
      assertTrue(e.getMessage().contains("remote.jsonld"), e.getMessage());
      assertEquals(0, requests.get());
    } finally {
      server.stop(0);
    }
  }
}
