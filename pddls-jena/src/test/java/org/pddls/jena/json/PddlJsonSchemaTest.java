package org.pddls.jena.json;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import com.networknt.schema.Error;
import com.networknt.schema.InputFormat;
import com.networknt.schema.Schema;
import com.networknt.schema.SchemaRegistry;
import com.networknt.schema.SpecificationVersion;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.jena.rdf.JsonLdContextForm;
import org.pddls.jena.rdf.PddlRdf;

/** The JSON Schema (draft 2020-12) describes what the encoder writes, JSON and JSON-LD, and rejects what it must. */
class PddlJsonSchemaTest {
  private static final Schema SCHEMA =
      SchemaRegistry.withDefaultDialect(SpecificationVersion.DRAFT_2020_12)
          .getSchema(PddlJson.class.getResourceAsStream(PddlJson.SCHEMA_RESOURCE));

  private static List<Error> validate(String json) {
    return SCHEMA.validate(json, InputFormat.JSON);
  }

  @TestFactory
  Stream<DynamicTest> everyEncodingIsValid() {
    List<Path> files = new ArrayList<>(Examples.exampleFiles());
    files.addAll(Examples.corpusSubset());
    Assumptions.assumeFalse(files.isEmpty(), "no examples or corpus found: skipped");
    return files.stream().map(f -> DynamicTest.dynamicTest(Examples.label(f), () -> {
      var d = Examples.parse(f);
      assertEquals(List.of(), validate(PddlJson.create().toJson(d)), "PDDL-JSON");
      assertEquals(List.of(), validate(PddlRdf.create().toJsonLdText(d)), "PDDL-JSON-LD");
      assertEquals(List.of(), validate(PddlRdf.create().toJsonLdText(d, JsonLdContextForm.REFERENCE)),
          "PDDL-JSON-LD, reference form");
    }));
  }

  @ParameterizedTest
  @ValueSource(strings = {
    "{\"@type\": \"pddl:Domain\"}",
    "{\"@type\": \"pddl:Domain\", \"pddl:domain\": \"d\", \"pddl:domian\": \"d\"}",
    "{\"pddl:domain\": \"d\", \"pddl:structure\": [{\"@type\": \"pddl:Action\", \"pddl:action\": \"a\","
        + " \"pddl:precondition\": \"(and (p))\"}]}",
    "{\"pddl:problem\": \"p\", \"pddl:domain\": \"d\", \"pddl:init\": [{\"@type\": \"pddl:TimedLiteral\","
        + " \"pddl:time\": 10, \"pddl:literal\": {\"@type\": \"pddl:Atom\", \"pddl:predicate\": \"q\"}}]}",
  })
  void invalidDocumentsAreRejected(String json) {
    assertFalse(validate(json).isEmpty());
  }
}
