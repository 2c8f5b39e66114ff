package org.pddls.jena.boundary;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.lang.EvaluationResult;
import org.junit.jupiter.api.Test;
import org.pddls.core.testing.ModuleBoundaries;
import org.pddls.jena.context.ContextResolver;

/** The boundary rule can fail: a deliberate import of another module's internal class is reported. */
class ModuleBoundaryRuleTest {

  @Test
  void reportsAnImportOfAnotherModulesInternalClass() {
    JavaClasses classes = new ClassFileImporter().importClasses(Trespasser.class);
    EvaluationResult result = ModuleBoundaries.rule("jena").evaluate(classes);
    assertTrue(result.hasViolation());
    assertTrue(result.getFailureReport().toString().contains("org.pddls.core.parser.internal.ParserEngine"),
        result.getFailureReport().toString());
  }

  @Test
  void allowsTheModulesOwnInternalPackagesAndOtherModulesApi() {
    JavaClasses classes = new ClassFileImporter().importClasses(ContextResolver.class);
    assertFalse(ModuleBoundaries.rule("jena").evaluate(classes).hasViolation());
  }
}
