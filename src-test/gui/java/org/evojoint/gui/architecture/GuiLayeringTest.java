package org.evojoint.gui.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/** The desktop application uses the core only; its ViewModels stay testable without the toolkit. */
@AnalyzeClasses(packages = "org.evojoint", importOptions = ImportOption.DoNotIncludeTests.class)
class GuiLayeringTest {

    @ArchTest
    static final ArchRule theGuiUsesNoCliCode = noClasses().that().resideInAPackage("org.evojoint.gui..")
            .should().dependOnClassesThat().resideInAnyPackage("org.evojoint.cli..", "picocli..")
            .because("the command line and the desktop application are two front ends of the same core");

    @ArchTest
    static final ArchRule viewModelsNeedNoToolkit = noClasses().that().resideInAPackage("org.evojoint.gui..")
            .and().haveSimpleNameEndingWith("ViewModel")
            .should().dependOnClassesThat().resideInAnyPackage("javafx.scene..", "javafx.application..")
            .because("ViewModels are tested without starting JavaFX");

    @ArchTest
    static final ArchRule sharedStateNeedsNoToolkit = noClasses().that()
            .resideInAnyPackage("org.evojoint.gui.workspace..", "org.evojoint.gui.common..")
            .should().dependOnClassesThat().resideInAnyPackage("javafx.scene..", "javafx.application..")
            .because("the workspace and the common adapters are used by ViewModels and their tests");

    /** Each package is its own slice ({@code run} and {@code run.view} are two): views sit above their models. */
    @ArchTest
    static final ArchRule guiPackagesHaveNoCycles = slices().matching("org.evojoint.gui.(**)").should()
            .beFreeOfCycles();

    @ArchTest
    static final ArchRule theCoreUsesNoGuiCode = noClasses().that().resideOutsideOfPackage("org.evojoint.gui..")
            .should().dependOnClassesThat().resideInAnyPackage("org.evojoint.gui..", "javafx..")
            .because("the core is shared by every front end");
}
