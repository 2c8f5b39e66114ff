package org.pddls.planner;

import org.junit.jupiter.api.Test;
import org.pddls.core.testing.ModuleBoundaries;

/** This module uses the other modules through their API packages only. */
class ModuleBoundaryTest {

  @Test
  void usesNoInternalPackageOfAnotherModule() {
    ModuleBoundaries.check("planner");
  }
}
