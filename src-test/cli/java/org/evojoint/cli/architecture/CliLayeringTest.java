package org.evojoint.cli.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/** The command line uses the core; the core never uses the command line (nor picocli). */
@AnalyzeClasses(packages = "org.evojoint", importOptions = ImportOption.DoNotIncludeTests.class)
class CliLayeringTest {

    @ArchTest
    static final ArchRule coreNeverUsesTheCli = noClasses().that().resideOutsideOfPackage("org.evojoint.cli..")
            .should().dependOnClassesThat().resideInAnyPackage("org.evojoint.cli..", "picocli..")
            .because("the core is shared by every front end");

    @ArchTest
    static final ArchRule theCliUsesNoDesktopCode = noClasses().that().resideInAPackage("org.evojoint.cli..")
            .should().dependOnClassesThat().resideInAnyPackage("org.evojoint.gui..", "javafx..");
}
