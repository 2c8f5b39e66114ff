package org.pddls.junit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.pddls.junit.PddlsAssertions.assertEntailed;
import static org.pddls.junit.PddlsAssertions.assertSolvable;
import static org.pddls.junit.PddlsAssertions.assertUnsolvable;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

/** Under the extension, scenarios of the same knowledge share one resolver for the whole class. */
@ExtendWith(PddlsExtension.class)
class ExtensionReuseTest {

  @BeforeAll
  static void warm() {
    assertSolvable(Fixtures.pegsAndHolesWithObjects());
  }

  @Test
  void oneResolverPerKnowledgeSet(ScenarioResolvers resolvers) {
    assertEquals(1, resolvers.built(), "built in @BeforeAll");
    for (int i = 0; i < 5; i++) {
      assertSolvable(Fixtures.pegsAndHolesWithObjects());
      assertEntailed(Fixtures.pegsAndHolesWithObjects(), "(insertable CylindricalPillar_1 CylindricalHole_4)");
    }
    assertEquals(1, resolvers.built(), "the same knowledge, the same resolver");
    assertUnsolvable(Fixtures.pegsAndHoles().build());
    assertEquals(2, resolvers.built(), "other knowledge, a resolver of its own");
  }
}
