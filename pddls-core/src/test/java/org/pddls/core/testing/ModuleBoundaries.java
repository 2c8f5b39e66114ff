package org.pddls.core.testing;

import static com.tngtech.archunit.base.DescribedPredicate.not;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAPackage;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.lang.ArchRule;

/**
 * The boundary every product module keeps: its classes use other modules only through their API
 * packages, never through a package named {@code internal}. Each module's test runs {@link #check} on its
 * own production classes, so a forbidden import fails the build of the module that makes it.
 */
public final class ModuleBoundaries {
  private ModuleBoundaries() {}

  /**
   * The rule for the module whose packages lie under {@code org.pddls.<root>}: its classes depend on no
   * class in an {@code internal} package of another module.
   */
  public static ArchRule rule(String root) {
    String own = "org.pddls." + root + "..";
    return noClasses().that().resideInAPackage(own)
        .should().dependOnClassesThat(resideInAPackage("org.pddls..internal..").and(not(resideInAPackage(own))))
        .because("other modules are used through their API packages; 'internal' packages may change freely");
  }

  /**
   * The production classes of the module under {@code org.pddls.<root>} (tests excluded: ArchUnit's own
   * option knows Maven's {@code target/test-classes}, not a build folder moved by {@code -Dpddls.target}).
   */
  public static JavaClasses productionClasses(String root) {
    return new ClassFileImporter()
        .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
        .withImportOption(location -> !location.contains("/test-classes/"))
        .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_JARS)
        .importPackages("org.pddls." + root);
  }

  /** Fails with every offending dependency when the module's production classes break the rule. */
  public static void check(String root) {
    rule(root).check(productionClasses(root));
  }
}
