"""GLUT's pop-up menus: glutCreateMenu, entries and submenus, glutAttachMenu to a mouse button.

There is no pop-up list here: the entries of the menus attached to the window are numbered
depth-first (submenus flattened, "Colour > Red"); the window lists them in its help and prints them
when the menu's button is pressed, a digit then picks one, and `--keys menu=N` picks the N-th."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Menu:
    callback: object
    entries: list = field(default_factory=list)  # [label, value, submenu id or None]


def text(label) -> str:
    return label.decode("latin-1") if isinstance(label, bytes) else str(label)


class MenuCalls:
    """Mixed into GlutRuntime, which holds `menus`, `menu_id` and the window's `menus` by button."""

    def attached_menu(self, button: int) -> int | None:
        window = self.main_window()
        return window.menus.get(button) if window else None

    def menu_items(self) -> list[tuple[str, int, int]]:
        """Every entry of the menus attached to the window, submenus flattened depth-first:
        (label, menu id, value). The window lists them in its help; `menu=N` picks the N-th."""
        window = self.main_window()
        items: list = []
        seen: set[int] = set()

        def walk(menu_id: int, prefix: str) -> None:
            if menu_id in seen or menu_id not in self.menus:
                return
            seen.add(menu_id)
            for label, value, sub in self.menus[menu_id].entries:
                if sub is None:
                    items.append((prefix + label, menu_id, value))
                else:
                    walk(sub, f"{prefix}{label} > ")

        for menu_id in window.menus.values() if window else ():
            walk(menu_id, "")
        return items

    def choose_menu_item(self, index: int) -> None:
        items = self.menu_items()
        if not 1 <= index <= len(items):
            raise ValueError(f"menu={index}: the program's menus have {len(items)} entries")
        _label, menu_id, value = items[index - 1]
        self.menu_id = menu_id
        self.menus[menu_id].callback(value)

    def glutCreateMenu(self, callback):
        number = max(self.menus, default=0) + 1
        self.menus[number] = Menu(callback)
        self.menu_id = number
        return number

    def glutDestroyMenu(self, number):
        self.menus.pop(int(number), None)

    def glutSetMenu(self, number):
        self.menu_id = int(number)

    def glutGetMenu(self):
        return self.menu_id

    def _menu(self) -> Menu:
        if self.menu_id not in self.menus:
            raise RuntimeError("a glut menu call with no current menu (glutCreateMenu first)")
        return self.menus[self.menu_id]

    def glutAddMenuEntry(self, label, value):
        self._menu().entries.append([text(label), int(value), None])

    def glutAddSubMenu(self, label, submenu):
        self._menu().entries.append([text(label), 0, int(submenu)])

    def glutChangeToMenuEntry(self, item, label, value):
        self._menu().entries[int(item) - 1] = [text(label), int(value), None]

    def glutChangeToSubMenu(self, item, label, submenu):
        self._menu().entries[int(item) - 1] = [text(label), 0, int(submenu)]

    def glutRemoveMenuItem(self, item):
        del self._menu().entries[int(item) - 1]

    def glutAttachMenu(self, button):
        if self.window:
            self.window.menus[int(button)] = self.menu_id

    def glutDetachMenu(self, button):
        if self.window:
            self.window.menus.pop(int(button), None)
