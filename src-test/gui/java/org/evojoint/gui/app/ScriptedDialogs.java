package org.evojoint.gui.app;

import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Optional;

/** {@link Dialogs} answered from a script, recording what was asked; an unscripted question is a test failure. */
final class ScriptedDialogs implements Dialogs {

    final Deque<UnsavedChoice> unsavedAnswers = new ArrayDeque<>();
    final Deque<Optional<Path>> pathAnswers = new ArrayDeque<>();
    final Deque<Boolean> quitAnswers = new ArrayDeque<>();
    final List<String> asked = new ArrayList<>();

    ScriptedDialogs answer(UnsavedChoice c) {
        unsavedAnswers.add(c);
        return this;
    }

    ScriptedDialogs answer(Path p) {
        pathAnswers.add(Optional.ofNullable(p));
        return this;
    }

    @Override
    public UnsavedChoice unsavedChanges(String document) {
        asked.add("unsaved " + document);
        if (unsavedAnswers.isEmpty()) {
            throw new AssertionError("unexpected question: unsaved changes in " + document);
        }
        return unsavedAnswers.remove();
    }

    ScriptedDialogs answerQuit(boolean quit) {
        quitAnswers.add(quit);
        return this;
    }

    @Override
    public boolean quitWhileRunning(Path dir) {
        asked.add("quit while running " + dir.getFileName());
        if (quitAnswers.isEmpty()) {
            throw new AssertionError("unexpected question: quit while a run writes " + dir);
        }
        return quitAnswers.remove();
    }

    @Override
    public Optional<Path> saveFile(String title, Path suggested) {
        return path(title + " " + suggested.getFileName());
    }

    @Override
    public Optional<Path> openFile(String title) {
        return path(title);
    }

    @Override
    public Optional<Path> openDirectory(String title) {
        return path(title);
    }

    @Override
    public Optional<Path> runDirectory(Path suggested) {
        return path("run directory " + suggested.getFileName());
    }

    private Optional<Path> path(String question) {
        asked.add(question);
        if (pathAnswers.isEmpty()) {
            throw new AssertionError("unexpected question: " + question);
        }
        return pathAnswers.remove();
    }
}
