package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import jakarta.json.Json;
import jakarta.json.JsonValue;
import java.io.StringReader;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.core.model.Context;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.SourceSpan;

class JsonLdContextsTest {

  static Stream<Arguments> translations() {
    return Stream.of(
        Arguments.of(
            Fixtures.context("available", "uri:cril/action/available"),
            "{\"available\":\"uri:cril/action/available\"}"),
        Arguments.of(Fixtures.context("<", "https://example.org/ctx.jsonld"), "\"https://example.org/ctx.jsonld\""),
        Arguments.of(
            Fixtures.context("<", "https://example.org/a", "x", "http://x.org/x", "<", "b.jsonld", "y", "urn:y"),
            "[\"https://example.org/a\",{\"x\":\"http://x.org/x\"},\"b.jsonld\",{\"y\":\"urn:y\"}]"),
        // used as a prefix, IRI without a gen-delim: @prefix true
        Arguments.of(
            Fixtures.context("pddl", "uri:pddl", "domain", "pddl:domain"),
            "{\"pddl\":{\"@id\":\"uri:pddl\",\"@prefix\":true},\"domain\":\"pddl:domain\"}"),
        // ends in a gen-delim: JSON-LD makes it a prefix anyway, the plain string suffices
        Arguments.of(
            Fixtures.context("k", "http://example.org/kitchen#", "item", "k:Item"),
            "{\"k\":\"http://example.org/kitchen#\",\"item\":\"k:Item\"}"),
        // not used as a prefix: plain string
        Arguments.of(Fixtures.context("pddl", "uri:pddl"), "{\"pddl\":\"uri:pddl\"}"),
        // a repeated term opens a second object so nothing is lost
        Arguments.of(
            Fixtures.context("a", "urn:a1", "a", "urn:a2"), "[{\"a\":\"urn:a1\"},{\"a\":\"urn:a2\"}]"),
        Arguments.of(Fixtures.context("@vocab", "http://v.org/"), "{\"@vocab\":\"http://v.org/\"}"),
        Arguments.of(Fixtures.context(), "{}"));
  }

  @ParameterizedTest
  @MethodSource("translations")
  void translatesAndRoundTrips(Context c, String json) {
    JsonValue v = JsonLdContexts.toJsonLd(c);
    assertEquals(parse(json), v);
    assertEquals(c, JsonLdContexts.fromJsonLd(v, "t.jsonld"));
  }

  @Test
  void namesMarkPrefixesToo() {
    Context c = Fixtures.context("ex", "uri:ex");
    assertEquals(parse("{\"ex\":{\"@id\":\"uri:ex\",\"@prefix\":true}}"),
        JsonLdContexts.toJsonLd(c, List.of("ex:thing")));
  }

  @Test
  void formsAreCanonicalAfterJson() {
    Context angle =
        new Context(
            List.of(
                new org.pddls.core.model.TermMapping(
                    "a", new IriRef("http://x.org/a", IriRef.Form.ANGLE, SourceSpan.NONE), SourceSpan.NONE)),
            SourceSpan.NONE);
    Context back = JsonLdContexts.fromJsonLd(JsonLdContexts.toJsonLd(angle), "t");
    assertEquals(IriRef.Form.BARE, back.termMappings().get(0).iri().form());
    assertEquals(JsonLdContexts.canonicalize(angle), back);
  }

  @ParameterizedTest
  @ValueSource(
      strings = {
        "null",
        "[[\"a\"]]",
        "{\"a\":{\"@id\":\"urn:a\",\"@type\":\"@id\"}}",
        "{\"a\":{\"@reverse\":\"urn:a\"}}",
        "{\"@version\":1.1}",
        "42"
      })
  void rejectsWhatPddlsCannotWrite(String json) {
    assertThrows(ContextException.class, () -> JsonLdContexts.fromJsonLd(parse(json), "t.jsonld"));
  }

  static JsonValue parse(String json) {
    return Json.createReader(new StringReader("[" + json + "]")).readArray().get(0);
  }
}
