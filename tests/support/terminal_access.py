"""The operator terminal's access tokens, for the Python tests: read from the token file that
`guidefleet run`/`serve --token-file PATH` writes (docs/security.md), and presented as the text
client does (Authorization: Bearer) or as a page does (the address ?token=...)."""
import json
import os
import urllib.request

from waiting import wait_for

DIRECT = urllib.request.build_opener(urllib.request.ProxyHandler({}))  # loopback, never a proxy


def tokens(path, timeout=60):
    """{operator: token} from the token file, once the orchestrator has written it."""
    def read():
        if not os.path.exists(path):
            return None
        with open(path) as f:
            return {t["operator"]: t["token"] for t in json.load(f)["tokens"]}
    return wait_for(f"the token file {path}", read, timeout)


def page_address(url, token, **params):
    """The address that opens the terminal at `url` with `token` (and any further parameters)."""
    query = "&".join([f"token={token}"] + [f"{k}={v}" for k, v in params.items()])
    return f"{url}?{query}"


def get_json(url, token, timeout=5):
    """GET `url` with the token, as JSON; None when the server cannot be reached."""
    request = urllib.request.Request(url, headers={"Authorization": f"Bearer {token}"})
    try:
        with DIRECT.open(request, timeout=timeout) as r:
            return json.load(r)
    except OSError:
        return None
