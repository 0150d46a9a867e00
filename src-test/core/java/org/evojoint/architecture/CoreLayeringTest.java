package org.evojoint.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/**
 * The core's layering, kept by tests: its packages (quaternion math, constraints, datasets, genomes, networks,
 * training, evolution, experiments, JSON I/O, ...) depend on each other without cycles, and the core knows no
 * front end: no picocli, no JavaFX, nothing of {@code org.evojoint.cli} or {@code org.evojoint.gui}.
 */
@AnalyzeClasses(packages = "org.evojoint", importOptions = ImportOption.DoNotIncludeTests.class)
class CoreLayeringTest {

    @ArchTest
    static final ArchRule corePackagesHaveNoCycles = slices().matching("org.evojoint.(*)..")
            .should().beFreeOfCycles()
            .because("a package is a layer a reader can understand without the ones above it");

    @ArchTest
    static final ArchRule coreKnowsNoFrontEnd = noClasses().that().resideInAPackage("org.evojoint..")
            .should().dependOnClassesThat()
            .resideInAnyPackage("picocli..", "javafx..", "org.evojoint.cli..", "org.evojoint.gui..")
            .because("the command line and the desktop application are front ends of one core");
}
