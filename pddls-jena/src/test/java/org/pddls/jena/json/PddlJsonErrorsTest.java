package org.pddls.jena.json;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.ErrorHandler;

/** Bad PDDL-JSON: a PddlJsonException with the diagnostic code, at the line of the bad value. */
class PddlJsonErrorsTest {
  @ParameterizedTest(name = "{0}")
  @CsvSource(delimiter = '|', quoteCharacter = '`', value = {
    "broken JSON          | json-syntax       | 2 | `{\"@type\": \"pddl:Domain\",\n \"pddl:domain\": }`",
    "unknown key          | json-unknown-key  | 2 | `{\"@type\": \"pddl:Domain\",\n \"pddl:domian\": \"d\", \"pddl:domain\": \"d\"}`",
    "missing name         | json-missing-key  | 1 | `{\"@type\": \"pddl:Domain\"}`",
    "wrong shape          | json-wrong-shape  | 2 | `{\"@type\": \"pddl:Domain\", \"pddl:domain\": \"d\",\n \"pddl:predicates\": {}}`",
    "unknown kind         | json-unknown-kind | 3 | `{\"@type\": \"pddl:Domain\", \"pddl:domain\": \"d\", \"pddl:structure\": [\n {\"@type\": \"pddl:Action\", \"pddl:action\": \"a\",\n \"pddl:effect\": {\"@type\": \"pddl:Explode\"}}]}`",
    "number as a number   | json-wrong-shape  | 3 | `{\"@type\": \"pddl:Problem\", \"pddl:problem\": \"p\", \"pddl:domain\": \"d\",\n \"pddl:init\": [{\"@type\": \"pddl:TimedLiteral\",\n \"pddl:time\": 10, \"pddl:literal\": {\"@type\": \"pddl:Atom\", \"pddl:predicate\": \"q\"}}]}`",
    "duplicate key        | json-duplicate-key| 1 | `{\"@type\": \"pddl:Domain\", \"pddl:domain\": \"d\", \"pddl:domain\": \"e\"}`",
    "not a document       | json-wrong-shape  | 1 | `[1, 2]`",
    "bad document kind    | json-unknown-kind | 1 | `{\"@type\": \"pddl:Plan\"}`",
  })
  void badInputIsLocated(String what, String code, int line, String json) {
    PddlJsonException e =
        assertThrows(PddlJsonException.class, () -> PddlJson.create().read(json, "bad.json", ErrorHandler.silent()));
    assertEquals(code, e.errors().get(0).code(), e.getMessage());
    assertEquals(line, e.line(), e.getMessage());
    assertTrue(e.column() > 0 || line == 0, e.getMessage());
    assertEquals("bad.json", e.file());
  }

  @org.junit.jupiter.api.Test
  void everyErrorOfTheDocumentIsReportedInOnePass() {
    String json = "{\"@type\": \"pddl:Domain\", \"pddl:domain\": \"d\", \"pddl:x\": 1, \"pddl:y\": 2,"
        + " \"pddl:types\": [{\"pddl:typeName\": 3}]}";
    PddlJsonException e =
        assertThrows(PddlJsonException.class, () -> PddlJson.create().read(json, "bad.json", ErrorHandler.silent()));
    assertEquals(3, e.errors().size(), e.getMessage());
  }
}
