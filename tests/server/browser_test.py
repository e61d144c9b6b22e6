"""The supervisor page in a real headless Chromium, used as a person uses it: upload a picture,
read the decision, click a reward, watch the graph and the episodes change, answer from the
keyboard, undo, reload; and a second page following the first live. With
HYBRIDCAT_SCREENSHOTS=DIR it saves the screenshots that docs/api.md shows."""

import os
import subprocess
import tempfile
import unittest

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.common.exceptions import StaleElementReferenceException
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import WebDriverWait

from serve_process import HYBRIDCAT, Serve

SCREENSHOTS = os.environ.get("HYBRIDCAT_SCREENSHOTS")


def chromium(width=1280, height=900):
    options = webdriver.ChromeOptions()
    options.binary_location = os.environ.get("CHROMIUM", "/usr/bin/chromium")
    for argument in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                     "--disable-gpu", f"--window-size={width},{height}"):
        options.add_argument(argument)
    service = Service(os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver"))
    return webdriver.Chrome(service=service, options=options)


class SupervisorPageTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        pictures = os.path.join(self.dir.name, "pictures")
        subprocess.run([HYBRIDCAT, "render", "-o", pictures, "-n", "2", "--seed", "3", "-q"],
                       check=True, stdout=subprocess.DEVNULL)
        self.picture = os.path.join(pictures, "scene_00000.png")
        self.server = Serve(os.path.join(self.dir.name, "lab.db")).start()
        self.browser = chromium()
        self.wait = WebDriverWait(self.browser, 20)

    def tearDown(self):
        self.browser.quit()
        self.server.kill()
        self.dir.cleanup()

    def find(self, selector):
        return self.browser.find_element(By.CSS_SELECTOR, selector)

    def enabled(self, selector):
        """Whether the element is there and enabled, in one look (the page redraws it)."""
        return self.browser.execute_script(
            "const e = document.querySelector(arguments[0]); return e !== null && !e.disabled;",
            selector)

    def click(self, selector, browser=None):
        """Clicks the element once it is enabled, again if the page redrew it meanwhile."""
        browser = browser or self.browser
        for _ in range(20):
            WebDriverWait(browser, 20).until(lambda b: b.execute_script(
                "const e = document.querySelector(arguments[0]);"
                "return e !== null && !e.disabled;", selector))
            try:
                browser.find_element(By.CSS_SELECTOR, selector).click()
                return
            except StaleElementReferenceException:
                continue
        self.fail(f"{selector} kept being redrawn")

    def rows(self, browser=None):
        return (browser or self.browser).find_elements(By.CSS_SELECTOR, "#history tbody tr")

    def newest_row(self):
        """The text of the newest episode's row, in one look."""
        return self.browser.execute_script(
            "const r = document.querySelector('#history tbody tr');"
            "return r === null ? '' : r.textContent;")

    def open_page(self, browser):
        browser.get(self.server.url)
        WebDriverWait(browser, 20).until(
            lambda b: b.find_element(By.ID, "status").text == "live")

    def shoot(self, name, browser=None):
        if SCREENSHOTS:
            (browser or self.browser).save_screenshot(os.path.join(SCREENSHOTS, name))

    def test_a_person_trains_the_robot_in_the_page(self):
        self.open_page(self.browser)
        self.assertEqual(self.rows(), [])

        # Upload a picture: the decision, its reasons, the percentages and the figures appear.
        self.find("#file").send_keys(self.picture)
        self.wait.until(lambda b: "category 1 (new)" in self.find("#decision").text)
        self.wait.until(lambda b: b.execute_script(
            "const i = document.getElementById('figure-shape');"
            "return i !== null && i.complete && i.naturalWidth > 0;"))
        self.assertEqual(len(self.browser.find_elements(By.CSS_SELECTOR, "#figures img")), 4)
        self.assertIn("red", self.find("#bars").text)
        graph_before = self.find("#graph").get_attribute("innerHTML")
        self.shoot("supervisor_page.png")

        # Reward it with a click: stored, in the episodes, and the graph redrawn.
        self.click('button[data-reward="+"]')
        self.wait.until(lambda b: len(self.rows()) == 1)
        self.assertIn("positive", self.newest_row())
        self.wait.until(lambda b: self.find("#graph").get_attribute("innerHTML") != graph_before)
        self.assertTrue(self.browser.find_elements(By.CSS_SELECTOR, "#graph svg g.node"))
        self.assertEqual(self.server.call("GET", "/api/state")["episodes"], 1)

        # Typed values, answered from the keyboard: '-' is wrong.
        self.find("#values").send_keys("0 1 0 0 0 1\n")
        self.wait.until(lambda b: "typed" in self.find("#decision").text)
        self.wait.until(lambda b: self.enabled('button[data-reward="-"]'))
        self.find("body").send_keys("-")
        self.wait.until(lambda b: len(self.rows()) == 2)
        self.assertIn("negative", self.newest_row())
        self.assertEqual(len(self.browser.find_elements(By.CSS_SELECTOR, "#weights polyline")), 3)

        # Good, but not the best: a graded reward, stored as its number.
        self.find("#values").send_keys("1 0 0 0 1 0\n")
        self.wait.until(lambda b: self.enabled('button[data-reward="0.5"]'))
        self.click('button[data-reward="0.5"]')
        self.wait.until(lambda b: len(self.rows()) == 3)
        self.assertIn("0.5", self.newest_row())
        self.click("#undo")
        self.wait.until(lambda b: len(self.rows()) == 2)

        # Undo takes the last step back, in the page and in the store.
        self.click("#undo")
        self.wait.until(lambda b: len(self.rows()) == 1)
        self.assertEqual(self.server.call("GET", "/api/state")["episodes"], 1)

        # After a reload the page shows what the store holds.
        self.browser.refresh()
        self.wait.until(lambda b: len(self.rows()) == 1)
        self.assertIn("1 episodes", self.find("#counts").text)

    def test_two_pages_follow_each_other_live(self):
        other = chromium(390, 844)  # a phone's screen
        try:
            self.open_page(self.browser)
            self.open_page(other)
            # An object from the API (a robot) shows up in both pages without a reload.
            decision = self.server.call("POST", "/api/objects", {"values": [1, 0, 0, 0, 1, 0]})
            for page in (self.browser, other):
                WebDriverWait(page, 20).until(
                    lambda b: "category 1 (new)" in b.find_element(By.ID, "decision").text)
            self.shoot("supervisor_phone.png", other)
            # One page answers; the other sees the episode, and its own answer is refused.
            self.click('button[data-reward="fruit-basket"]', other)
            WebDriverWait(self.browser, 20).until(lambda b: len(self.rows(b)) == 1)
            with self.assertRaises(Exception):
                self.server.call("POST", f"/api/objects/{decision['id']}/reward", {"reward": "+"})
            self.assertEqual(self.server.call("GET", "/api/state")["episodes"], 1)
        finally:
            other.quit()

    def test_a_table_is_taken_object_by_object_and_a_color_corrected(self):
        # A server of its own that shows every object of a picture and keeps corrected colors.
        self.server.kill()
        tables = os.path.join(self.dir.name, "tables")
        subprocess.run([HYBRIDCAT, "render", "-o", tables, "-n", "1", "--max-objects", "3",
                        "--min-objects", "3", "--seed", "4", "--width", "480", "--height", "360",
                        "-q"], check=True, stdout=subprocess.DEVNULL)
        labels = os.path.join(self.dir.name, "kept", "corrections.csv")
        self.server = Serve(os.path.join(self.dir.name, "table.db"), "--all-objects",
                            "--corrections", labels).start()
        self.open_page(self.browser)
        self.find("#file").send_keys(os.path.join(tables, "table_00000.png"))
        self.wait.until(lambda b: "Object 1 of" in self.find("#scene").text)
        objects = self.server.call("GET", "/api/state")["pending"]["scene"]["objects"]
        self.assertGreaterEqual(objects, 2)
        self.wait.until(lambda b: b.execute_script(
            "const i = document.getElementById('figure-scene');"
            "return i !== null && i.complete && i.naturalWidth > 0;"))

        # The person types a color the models do not know: kept, and said to be new.
        self.assertEqual(
            self.browser.execute_script(
                "return [...document.querySelectorAll('#color-names option')].map(o => o.value)"),
            ["red", "green", "yellow", "brown"])
        self.find("#color-choice").send_keys("orange")
        self.click("#correct-color")
        self.wait.until(lambda b: "kept as orange" in self.find("#color-kept").text)
        self.assertIn("do not know", self.find("#message").text)
        # Then thinks better of it: the first object is really brown, and keeps one row.
        self.find("#color-choice").clear()
        self.find("#color-choice").send_keys("brown")
        self.click("#correct-color")
        self.wait.until(lambda b: "kept as brown" in self.find("#color-kept").text)
        self.assertIn("train --adapt --photos", self.find("#message").text)
        self.shoot("supervisor_scene.png")
        with open(labels) as f:
            rows = [line.strip().split(",") for line in f][1:]
        self.assertEqual(len(rows), 1)
        self.assertEqual(rows[0][1], "brown")
        self.assertTrue(os.path.exists(os.path.join(os.path.dirname(labels), rows[0][0])))

        # Each reward brings the next object, until the picture is done.
        for k in range(1, objects + 1):
            self.wait.until(lambda b: f"Object {k} of {objects}" in self.find("#scene").text)
            self.click('button[data-reward="+"]')
            self.wait.until(lambda b: len(self.rows()) == k)
        self.wait.until(lambda b: self.find("#scene").get_attribute("hidden") is not None)
        self.assertIn(f"object {objects} of {objects}", self.newest_row())
        self.assertTrue(self.find("#color-form").get_attribute("hidden") is not None)
        self.assertEqual(self.server.call("GET", "/api/state")["episodes"], objects)

    def test_a_color_named_in_the_page_is_known_from_the_next_picture(self):
        # A server that adapts the models as soon as a corrected picture is answered.
        self.server.kill()
        labels = os.path.join(self.dir.name, "kept", "corrections.csv")
        models = os.path.join(self.dir.name, "models")
        self.server = Serve(os.path.join(self.dir.name, "named.db"), "--corrections", labels,
                            "--adapt-into", models).start()
        blue = []
        for k in range(2):
            # A blue block on a grey table (BGR), none of the four colors.
            path = os.path.join(self.dir.name, f"blue_{k}.ppm")
            width, height = 320, 240
            pixels = bytearray()
            for y in range(height):
                for x in range(width):
                    inside = 90 + 4 * k <= x < 210 + 4 * k and 70 + 3 * k <= y < 150 + 3 * k
                    pixels += bytes((30, 60 + 6 * k, 200) if inside else (190, 190, 190))
            with open(path, "wb") as f:
                f.write(b"P6 %d %d 255\n" % (width, height) + bytes(pixels))
            blue.append(path)
        self.open_page(self.browser)
        self.find("#file").send_keys(blue[0])
        self.wait.until(lambda b: "category 1 (new)" in self.find("#decision").text)
        self.assertNotIn("blue", self.find("#bars").text)
        self.find("#color-choice").send_keys("blue")
        self.click("#correct-color")
        self.wait.until(lambda b: "kept as blue" in self.find("#color-kept").text)
        self.assertIn("once this picture is answered", self.find("#message").text)
        self.click('button[data-reward="+"]')
        self.wait.until(lambda b: "adapted to 1 corrected picture" in self.find("#message").text)
        self.assertIn("new colors: blue", self.find("#message").text)
        self.assertTrue(os.path.exists(os.path.join(models, "color_mlp.yml")))

        # The next blue block is perceived blue, and blue is among the colors to pick.
        self.find("#file").send_keys(blue[1])
        self.wait.until(lambda b: "blue" in self.find("#bars").text)
        self.wait.until(lambda b: "blue" in b.execute_script(
            "return [...document.querySelectorAll('#color-names option')].map(o => o.value)"))
        features = self.server.call("GET", "/api/state")["features"][0]["characteristics"]
        self.assertEqual(features, ["red", "green", "yellow", "brown", "blue"])

    def test_a_refused_upload_is_explained(self):
        self.open_page(self.browser)
        text = os.path.join(self.dir.name, "notes.png")
        with open(text, "w") as f:
            f.write("not a picture")
        self.find("#file").send_keys(text)
        self.wait.until(lambda b: "not a picture" in self.find("#message").text)
        self.assertEqual(self.server.call("GET", "/api/state")["episodes"], 0)


if __name__ == "__main__":
    unittest.main()
